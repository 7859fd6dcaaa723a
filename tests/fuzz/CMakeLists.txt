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
aeos_fuzz_target(fuzz_model_meta fuzz_model_meta.cpp)

# The command line: the real subcommand registrations (app/cli), parsed and never run. Two pieces
# cannot be compiled by clang 14 and are left out: aeos_learn (LibTorch's headers fail in C++20
# mode: std::vector<c10::IValue> of an incomplete type) and render/scene_draw.cpp (its lambdas
# capture structured bindings, which clang supports from version 16). learn_stub.cpp registers a
# "dqn" that throws, so the scheduler list is the real one; every other symbol of the two stays
# unresolved, which a non-PIE link turns into address 0 (it would crash if called; the fuzzer only
# parses and never runs a subcommand).
set(cli ${PROJECT_SOURCE_DIR}/app/cli)
aeos_fuzz_target(fuzz_cli fuzz_cli.cpp learn_stub.cpp ${cli}/command_line.cpp ${cli}/cmd_generate.cpp
  ${cli}/cmd_inspect.cpp ${cli}/cmd_schedule.cpp ${cli}/cmd_evaluate.cpp ${cli}/cmd_train.cpp
  ${cli}/cmd_render.cpp ${cli}/cmd_demo.cpp)
find_package(OpenMP REQUIRED)
target_link_libraries(fuzz_cli PRIVATE aeos_render_offscreen CLI11::CLI11 OpenMP::OpenMP_CXX)
get_target_property(render_sources aeos_render SOURCES)
list(FILTER render_sources EXCLUDE REGEX "scene_draw\\.cpp$")
set_property(TARGET aeos_render PROPERTY SOURCES ${render_sources})
target_link_options(fuzz_cli PRIVATE -no-pie -Wl,--unresolved-symbols=ignore-all)
set_target_properties(fuzz_cli PROPERTIES POSITION_INDEPENDENT_CODE OFF)
