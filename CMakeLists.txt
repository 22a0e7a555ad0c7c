cmake_minimum_required(VERSION 3.25)
project(bowconnect VERSION 0.1.0 LANGUAGES C CXX)

# Release by default: the planner's speed targets are measured on optimised builds.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(BOWC_WERROR "Treat warnings as errors" OFF)
add_compile_options(-Wall -Wextra)
if(BOWC_WERROR)
  add_compile_options(-Werror)
endif()

# The fuzz targets of tests/fuzz/ as libFuzzer binaries (clang; scripts/sanitizer-build asan).
# libFuzzer's coverage goes only on the code that parses input (BOWC_FUZZ_COVERAGE, used by
# planner/ and server/): on the numeric code it tripled the sanitizer tests' time.
option(BOWC_FUZZ "Build the fuzz targets as libFuzzer binaries (clang only)" OFF)
set(BOWC_FUZZ_COVERAGE $<$<BOOL:${BOWC_FUZZ}>:-fsanitize=fuzzer-no-link>)

# Every dependency comes from Debian 12 (deps/debian-packages.txt).
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(PNG REQUIRED)
find_package(embree 3 REQUIRED)
# FCL is the tests' independent reference for the distance between two boxes
# (tests/world/oriented_box_test.cpp). The planner does not link it: exact distances for our
# obstacles are analytic (boxes, discs, polygons, squares of occupancy maps; a rectangle
# footprint against a rectangle by the separating axis theorem, allocation-free) or come from
# Embree's BVH point queries with ray-parity signs (meshes), and FCL offers neither a signed
# distance nor an inside test for meshes. See planner/world/mesh_obstacle.hpp.
find_package(fcl REQUIRED)
# OMPL 1.5 gives OMPL_INCLUDE_DIRS / OMPL_LIBRARIES and no imported target; it hosts the
# baseline planners (RRT, SST, EST, KPIECE, PDST) on our own models and worlds.
find_package(ompl REQUIRED)
find_package(Threads REQUIRED)

add_subdirectory(planner)
add_subdirectory(cli)
add_subdirectory(server)

# The tests and micro-benchmarks are left out when GoogleTest or Google Benchmark is missing
# (scripts/run installs only what the server needs), unless BOWC_REQUIRE_TESTS says they
# must be there (scripts/test: a missing package fails the configure, not silently the suite).
option(BOWC_REQUIRE_TESTS "Fail when GoogleTest or Google Benchmark is missing" OFF)
if(BOWC_REQUIRE_TESTS)
  set(BOWC_TEST_DEPS REQUIRED)
else()
  set(BOWC_TEST_DEPS QUIET)
endif()
include(CTest)
if(BUILD_TESTING)
  find_package(GTest ${BOWC_TEST_DEPS})
  if(GTest_FOUND)
    add_subdirectory(tests)
  else()
    message(STATUS "GoogleTest not found: no tests (scripts/test installs it)")
  endif()
endif()

option(BOWC_BUILD_BENCH "Build the Google Benchmark micro-benchmarks" ON)
if(BOWC_BUILD_BENCH)
  find_package(benchmark ${BOWC_TEST_DEPS})
  if(benchmark_FOUND)
    add_subdirectory(bench)
  else()
    message(STATUS "Google Benchmark not found: no micro-benchmarks (scripts/test installs it)")
  endif()
endif()
