cmake_minimum_required(VERSION 3.25)
project(aeos_planner VERSION 0.1.0 LANGUAGES CXX)

# C++20 for the core and the apps (defaulted comparisons, designated initialisers).
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(AEOS_BUILD_TESTS "Build the GoogleTest suite" ON)
option(AEOS_BUILD_BENCH "Build the Google Benchmark suite" ON)
option(AEOS_SANITIZE "Build aeos_core, aeos_learn, aeos and the core test executables with ASan + UBSan (docs/robustness.md)" OFF)
option(AEOS_FUZZ "Build the libFuzzer targets in tests/fuzz (needs CMAKE_CXX_COMPILER=clang++)" OFF)

# aeos_sanitize(target): ASan + UBSan on one target (no-op unless AEOS_SANITIZE). Applied to our
# own code only; LibTorch, Mesa and ImGui stay uninstrumented (see docs/robustness.md).
set(AEOS_SANITIZE_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
function(aeos_sanitize target)
  if(AEOS_SANITIZE)
    target_compile_options(${target} PRIVATE ${AEOS_SANITIZE_FLAGS})
    target_link_options(${target} PRIVATE ${AEOS_SANITIZE_FLAGS})
  endif()
endfunction()

add_compile_options(-Wall -Wextra -Wpedantic)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)

add_subdirectory(core)
add_subdirectory(render)
add_subdirectory(app)
aeos_sanitize(aeos_core)
aeos_sanitize(aeos_learn)
aeos_sanitize(aeos)

if(AEOS_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(AEOS_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
