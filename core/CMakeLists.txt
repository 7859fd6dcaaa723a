# aeos_core: geometry, weather, scenario and instance I/O. No GL, no GUI, no torch.
add_library(aeos_core STATIC
  geometry/orbit.cpp
  geometry/frames.cpp
  geometry/attitude.cpp
  geometry/transition.cpp
  geometry/gsd.cpp
  geometry/visibility.cpp
  weather/strip_frame.cpp
  weather/polygon.cpp
  weather/clouds.cpp
  weather/turbulence.cpp
  weather/normal.cpp
  scenario/scenario.cpp
  scenario/scenario_json.cpp
  scenario/instance.cpp
  scenario/placement.cpp
  scenario/instance_json.cpp
  scenario/json_reader.cpp
  scenario/instance_stats.cpp
  io/files.cpp
  learn/model_meta.cpp   # torch-free: model metadata and the manifest (fuzzed)
  learn/train_config.cpp # torch-free: training settings' ranges (CLI and model files)
  schedule/graph.cpp
  schedule/environment.cpp
  schedule/check.cpp
  schedule/metrics.cpp
  schedule/baselines.cpp
  schedule/greedy.cpp
  schedule/exact.cpp
  schedule/schedulers.cpp
  schedule/schedule_json.cpp
  eval/evaluation.cpp
  eval/summary.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/embedded_scenarios.cpp
)

# The default scenario and the paper's four cases are compiled into the library so `aeos` works
# without any file at hand.
foreach(name default case1 case2 case3 case4)
  string(TOUPPER ${name} upper)
  file(READ ${PROJECT_SOURCE_DIR}/scenarios/${name}.json AEOS_${upper}_SCENARIO_JSON)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenarios/${name}.json)
endforeach()
configure_file(scenario/embedded_scenarios.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/embedded_scenarios.cpp @ONLY)

target_include_directories(aeos_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(aeos_core PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json)

# aeos_learn: the learned scheduler, the only library that sees torch headers.
find_package(Torch REQUIRED)
add_library(aeos_learn STATIC
  learn/network.cpp
  learn/batch.cpp
  learn/model_file.cpp
  learn/dqn_train.cpp
  learn/dqn_policy.cpp
)
execute_process(COMMAND git rev-parse --short HEAD WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                OUTPUT_VARIABLE AEOS_GIT_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT AEOS_GIT_COMMIT)
  set(AEOS_GIT_COMMIT unknown)
endif()
target_compile_definitions(aeos_learn PRIVATE AEOS_GIT_COMMIT="${AEOS_GIT_COMMIT}"
                                              AEOS_SOURCE_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")
# Torch's headers trip -Wpedantic/-Wextra; keep our warnings for our code only where possible.
target_compile_options(aeos_learn PRIVATE -Wno-unused-parameter)
target_link_libraries(aeos_learn PUBLIC aeos_core PRIVATE ${TORCH_LIBRARIES})
