cmake_minimum_required(VERSION 3.25)
project(sidestep VERSION 0.1.0 LANGUAGES CXX)

# Release by default: the reproduction must run in minutes.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# Determinism: no fused multiply-add contraction, never -ffast-math.
add_compile_options(-Wall -Wextra -Wpedantic -ffp-contract=off -fno-fast-math)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(box2d 2.4 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(PNG REQUIRED)
find_package(ZLIB REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(Threads REQUIRED)
find_package(benchmark REQUIRED)
find_package(Catch2 2 REQUIRED)

include(cmake/SidestepModule.cmake)

add_subdirectory(core)
add_subdirectory(tracker)
add_subdirectory(planner)
add_subdirectory(sim)
add_subdirectory(bench)
include(cmake/SidestepInstall.cmake)

enable_testing()
add_subdirectory(tests)
sidestep_check_layering()
