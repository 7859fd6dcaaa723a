find_package(GTest REQUIRED)
include(GoogleTest)

function(aeos_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE aeos_core GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    AEOS_SOURCE_DIR="${PROJECT_SOURCE_DIR}" AEOS_BINARY="$<TARGET_FILE:aeos>")
  aeos_sanitize(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS core)
endfunction()

aeos_test(geometry_tests
  geometry/orbit_test.cpp geometry/attitude_test.cpp geometry/transition_test.cpp
  geometry/gsd_test.cpp geometry/visibility_test.cpp)
aeos_test(weather_tests
  weather/polygon_test.cpp weather/clouds_test.cpp weather/turbulence_test.cpp weather/strip_frame_test.cpp)
aeos_test(scenario_tests
  scenario/scenario_test.cpp scenario/bad_input_test.cpp scenario/instance_test.cpp)
aeos_test(schedule_tests schedule/schedulers_test.cpp schedule/environment_test.cpp)
aeos_test(cli_tests cli/cli_test.cpp cli/robustness_test.cpp)
aeos_test(model_meta_tests learn/model_meta_test.cpp)  # torch-free

# The learned scheduler (torch): its own executable and CTest label so it can be run or skipped apart.
find_package(Torch REQUIRED)
add_executable(learn_tests learn/learn_test.cpp)
target_link_libraries(learn_tests PRIVATE aeos_learn ${TORCH_LIBRARIES} GTest::gtest GTest::gtest_main)
target_compile_options(learn_tests PRIVATE -Wno-unused-parameter)
gtest_discover_tests(learn_tests DISCOVERY_TIMEOUT 120 PROPERTIES LABELS learn)
add_dependencies(cli_tests aeos)

# Rendering (OSMesa/EGL, llvmpipe on CI): label `render`.
add_executable(render_tests render/render_test.cpp render/render_cli_test.cpp)
target_link_libraries(render_tests PRIVATE aeos_render_offscreen GTest::gtest GTest::gtest_main)
target_compile_definitions(render_tests PRIVATE
  AEOS_SOURCE_DIR="${PROJECT_SOURCE_DIR}" AEOS_BINARY="$<TARGET_FILE:aeos>")
add_dependencies(render_tests aeos)
gtest_discover_tests(render_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS render)

if(AEOS_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_executable(aeos_bench bench/bench_generate.cpp bench/bench_schedule.cpp bench/bench_learn.cpp)
  target_link_libraries(aeos_bench PRIVATE aeos_core aeos_learn benchmark::benchmark benchmark::benchmark_main)
  set_target_properties(aeos_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
endif()

# The studio under Xvfb: label `studio`. One X server at a time (xvfb-run -a races when two start
# together), hence the resource lock.
add_executable(studio_tests studio/studio_test.cpp)
target_link_libraries(studio_tests PRIVATE aeos_render GTest::gtest GTest::gtest_main)
target_compile_definitions(studio_tests PRIVATE AEOS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  AEOS_BINARY="$<TARGET_FILE:aeos>" AEOS_STUDIO="$<TARGET_FILE:aeos-studio>")
add_dependencies(studio_tests aeos aeos-studio)
gtest_discover_tests(studio_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS studio RESOURCE_LOCK xvfb TIMEOUT 300)
