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

add_compile_options(-Wall -Wextra -Wpedantic)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)

add_subdirectory(core)
add_subdirectory(render)
add_subdirectory(app)

if(AEOS_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
