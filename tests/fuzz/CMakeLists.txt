# libFuzzer targets (docs/robustness.md). Configure with
#   CXX=clang++ cmake -S . -B build-fuzz -DAEOS_FUZZ=ON -DAEOS_BUILD_TESTS=OFF -DAEOS_BUILD_BENCH=OFF
# and run them with scripts/fuzz. aeos_core is instrumented for coverage, ASan and UBSan; LibTorch,
# Mesa and ImGui are not.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "AEOS_FUZZ needs clang (libFuzzer): CXX=clang++ or -DCMAKE_CXX_COMPILER=clang++")
endif()

set(AEOS_FUZZ_FLAGS -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                    -fno-omit-frame-pointer -g)
target_compile_options(aeos_core PRIVATE ${AEOS_FUZZ_FLAGS})

function(aeos_fuzz_target name)
  add_executable(${name} ${ARGN})
  target_compile_options(${name} PRIVATE ${AEOS_FUZZ_FLAGS})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(${name} PRIVATE aeos_core)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
endfunction()

aeos_fuzz_target(fuzz_scenario fuzz_scenario.cpp)
aeos_fuzz_target(fuzz_instance fuzz_instance.cpp)
aeos_fuzz_target(fuzz_schedule fuzz_schedule.cpp)
aeos_fuzz_target(fuzz_eval_csv fuzz_eval_csv.cpp)

# The command line: the real subcommand registrations (app/cli), parsed and never run.
set(cli ${PROJECT_SOURCE_DIR}/app/cli)
aeos_fuzz_target(fuzz_cli fuzz_cli.cpp ${cli}/command_line.cpp ${cli}/cmd_generate.cpp ${cli}/cmd_inspect.cpp
  ${cli}/cmd_schedule.cpp ${cli}/cmd_evaluate.cpp ${cli}/cmd_train.cpp ${cli}/cmd_render.cpp ${cli}/cmd_demo.cpp)
find_package(OpenMP REQUIRED)
target_link_libraries(fuzz_cli PRIVATE aeos_learn aeos_render_offscreen CLI11::CLI11 OpenMP::OpenMP_CXX)
