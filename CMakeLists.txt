cmake_minimum_required(VERSION 3.18)
project(grasp VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(GRASP_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(GRASP_BUILD_TESTS "Build the GoogleTest suite" ON)
option(GRASP_BUILD_BENCH "Build the Google Benchmark executable" ON)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)
find_package(nlohmann_json 3.2 REQUIRED)
find_path(CLI11_INCLUDE_DIR CLI/CLI.hpp REQUIRED)
find_path(GLPK_INCLUDE_DIR glpk.h REQUIRED)
find_library(GLPK_LIBRARY glpk REQUIRED)
find_package(assimp REQUIRED)
find_package(fcl REQUIRED)
find_package(CGAL REQUIRED)
find_package(OpenSSL REQUIRED)

add_compile_options(-Wall -Wextra -Wpedantic)
if(GRASP_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# CGAL's usage requirements include -frounding-math, which stops g++ from
# vectorising; keep them to the one file that includes CGAL.
add_library(grasp_surface OBJECT src/surface.cpp)
target_include_directories(grasp_surface PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(grasp_surface PRIVATE Eigen3::Eigen CGAL::CGAL)
# g++ 12 reports false "maybe uninitialized" inside CGAL's and Boost's headers.
target_compile_options(grasp_surface PRIVATE -Wno-maybe-uninitialized)

# The core library: all logic lives here; the executable is a thin CLI.
add_library(grasp_core
  src/wrench.cpp
  src/force_distribution.cpp
  src/force_distribution_batch.cpp
  src/optimal.cpp
  src/json_io.cpp
  src/atomic_file.cpp
  src/mesh_io.cpp
  $<TARGET_OBJECTS:grasp_surface>
  src/hand.cpp
  src/reachability.cpp
  src/sampler.cpp
  src/heuristic.cpp
  src/planner.cpp
  src/pipeline.cpp
  src/batch.cpp)
target_include_directories(grasp_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_include_directories(grasp_core PRIVATE ${GLPK_INCLUDE_DIR})
# Heavy libraries stay private: their headers appear in one .cpp each.
target_link_libraries(grasp_core
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json Threads::Threads
  PRIVATE ${GLPK_LIBRARY} assimp::assimp fcl OpenSSL::Crypto gmp mpfr)
# sqrt without errno lets g++ vectorize the batched solver's loops.
set_source_files_properties(src/force_distribution.cpp src/force_distribution_batch.cpp
  PROPERTIES COMPILE_OPTIONS "-fno-math-errno")

add_executable(grasp src/cli/main.cpp)
target_include_directories(grasp PRIVATE ${CLI11_INCLUDE_DIR})
target_link_libraries(grasp PRIVATE grasp_core)

if(GRASP_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_executable(grasp_tests
    tests/wrench_test.cpp
    tests/force_distribution_test.cpp
    tests/force_distribution_property_test.cpp
    tests/force_distribution_batch_test.cpp
    tests/optimal_test.cpp
    tests/json_io_test.cpp
    tests/mesh_test.cpp
    tests/surface_test.cpp
    tests/hand_test.cpp
    tests/heuristic_test.cpp
    tests/planner_test.cpp)
  target_link_libraries(grasp_tests PRIVATE grasp_core GTest::gtest GTest::gtest_main)
  target_compile_definitions(grasp_tests PRIVATE GRASP_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  gtest_discover_tests(grasp_tests DISCOVERY_TIMEOUT 60)
  # End-to-end tests of the executable: exit codes, messages, atomic output.
  add_test(NAME cli_solve COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/cli_solve_test.sh
           $<TARGET_FILE:grasp> ${CMAKE_CURRENT_SOURCE_DIR})
  add_test(NAME cli_batch COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/cli_batch_test.sh
           $<TARGET_FILE:grasp> ${CMAKE_CURRENT_SOURCE_DIR})
  # Behaviour lock: byte-identical output (timings aside) for the examples,
  # meshes/, the YCB objects and every bad file in tests/data/.
  add_test(NAME golden COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/golden/check.sh
           $<TARGET_FILE:grasp> ${CMAKE_CURRENT_SOURCE_DIR})
  add_test(NAME cli_plan COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/cli_plan_test.sh
           $<TARGET_FILE:grasp> ${CMAKE_CURRENT_SOURCE_DIR})
endif()

if(GRASP_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_executable(grasp_bench bench/solve_bench.cpp bench/batch_bench.cpp)
  target_link_libraries(grasp_bench PRIVATE grasp_core benchmark::benchmark)
endif()
