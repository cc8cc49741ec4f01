cmake_minimum_required(VERSION 3.18)
project(grasp VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(GRASP_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(GRASP_WERROR "Treat compiler warnings as errors (CI turns this on)" OFF)
option(GRASP_BUILD_TESTS "Build the GoogleTest suite" ON)
option(GRASP_BUILD_BENCH "Build the Google Benchmark executable" ON)
option(GRASP_BUILD_PYTHON "Build the Python module grasp (pybind11)" ON)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)
find_package(nlohmann_json 3.2 REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_path(GLPK_INCLUDE_DIR glpk.h REQUIRED)
find_library(GLPK_LIBRARY glpk REQUIRED)
find_package(assimp REQUIRED)
find_package(fcl REQUIRED)
find_package(CGAL REQUIRED)
find_package(OpenSSL REQUIRED)
find_path(QHULL_INCLUDE_DIR libqhull_r/libqhull_r.h REQUIRED)
find_library(QHULL_R_LIBRARY qhull_r REQUIRED)
find_package(pugixml REQUIRED)
# Kinematic hands: URDFs through liburdfdom (src/io/urdf_hand.cpp only).
find_package(urdfdom REQUIRED)
find_library(CONSOLE_BRIDGE_LIBRARY console_bridge REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(MINIZIP REQUIRED IMPORTED_TARGET minizip)

# Warnings, -Werror and the sanitizers, for each of our own targets (never for
# the libraries we find).
add_library(grasp_warnings INTERFACE)
target_compile_options(grasp_warnings INTERFACE -Wall -Wextra -Wpedantic
                       $<$<BOOL:${GRASP_WERROR}>:-Werror>)
if(GRASP_SANITIZE)
  target_compile_options(grasp_warnings INTERFACE -fsanitize=address,undefined
                         -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  target_link_options(grasp_warnings INTERFACE -fsanitize=address,undefined)
endif()

# The stages, along the data flow; each is a folder in include/grasp/, src/ and
# tests/. A .cpp dropped into src/<stage>/ is part of the library.
set(GRASP_STAGES common mesh surface sample reach solve score plan io batch)
set(GRASP_SOURCES)
foreach(stage IN LISTS GRASP_STAGES)
  file(GLOB_RECURSE stage_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/${stage}/*.cpp)
  list(APPEND GRASP_SOURCES ${stage_sources})
endforeach()

# CGAL's usage requirements include -frounding-math, which stops g++ from
# vectorising; keep them to the surface stage's files.
file(GLOB GRASP_CGAL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/surface/*.cpp)
list(REMOVE_ITEM GRASP_SOURCES ${GRASP_CGAL_SOURCES})
add_library(grasp_surface OBJECT ${GRASP_CGAL_SOURCES})
set_target_properties(grasp_surface PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(grasp_surface PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include
                           ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(grasp_surface PRIVATE Eigen3::Eigen CGAL::CGAL grasp_warnings)
# g++ 12 reports false "maybe uninitialized" inside CGAL's and Boost's headers.
target_compile_options(grasp_surface PRIVATE -Wno-maybe-uninitialized)

# The library: all logic lives here; the executable is a thin CLI.
add_library(grasp_core ${GRASP_SOURCES} $<TARGET_OBJECTS:grasp_surface>)
set_target_properties(grasp_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(grasp_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                           PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src ${GLPK_INCLUDE_DIR} ${QHULL_INCLUDE_DIR})
# Heavy libraries and the JSON library stay private: their headers appear only
# in .cpp files, never in include/grasp/.
target_link_libraries(grasp_core
  PUBLIC Eigen3::Eigen Threads::Threads grasp_warnings
  PRIVATE nlohmann_json::nlohmann_json ${GLPK_LIBRARY} ${QHULL_R_LIBRARY} assimp::assimp OpenSSL::Crypto gmp mpfr
          pugixml::pugixml PkgConfig::MINIZIP fcl ${urdfdom_LIBRARIES} ${CONSOLE_BRIDGE_LIBRARY})
target_include_directories(grasp_core PRIVATE ${urdfdom_INCLUDE_DIRS})
# The shipped hands' folder, for `--hand NAME` from the build tree ($GRASP_HANDS_DIR wins).
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/src/io/urdf_hand.cpp PROPERTIES
  COMPILE_DEFINITIONS GRASP_SOURCE_HANDS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/hands")
# The viewer's pages embed three.js (Debian's libjs-three) and src/io/viewer/:
# generated into one source at configure time, re-run when those files change.
find_file(GRASP_THREE_JS three.min.js PATHS /usr/share/javascript/three NO_DEFAULT_PATH REQUIRED)
find_file(GRASP_ORBIT_JS OrbitControls.js PATHS /usr/share/javascript/three/examples/js/controls
          NO_DEFAULT_PATH REQUIRED)
set(GRASP_VIEWER_INPUTS ${GRASP_THREE_JS} ${GRASP_ORBIT_JS}
    ${CMAKE_CURRENT_SOURCE_DIR}/src/io/viewer/viewer.js ${CMAKE_CURRENT_SOURCE_DIR}/src/io/viewer/viewer.css)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${GRASP_VIEWER_INPUTS})
include(cmake/embed_viewer_assets.cmake)
set(GRASP_VIEWER_ASSETS ${CMAKE_CURRENT_BINARY_DIR}/generated/viewer_assets.cpp)
grasp_embed_viewer_assets(${GRASP_VIEWER_ASSETS} ${GRASP_VIEWER_INPUTS})
target_sources(grasp_core PRIVATE ${GRASP_VIEWER_ASSETS})
# ISO C++ only promises 65536-character literals; g++ takes these (850 kB) fine.
set_source_files_properties(${GRASP_VIEWER_ASSETS} PROPERTIES COMPILE_OPTIONS "-Wno-overlength-strings")

# sqrt without errno lets g++ vectorize the solver's loops.
file(GLOB GRASP_SOLVE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/solve/*.cpp)
set_source_files_properties(${GRASP_SOLVE_SOURCES} PROPERTIES COMPILE_OPTIONS "-fno-math-errno")

file(GLOB GRASP_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/cli/*.cpp)
add_executable(grasp ${GRASP_CLI_SOURCES})
target_include_directories(grasp PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(grasp PRIVATE grasp_core CLI11::CLI11 nlohmann_json::nlohmann_json)

# Shared fixtures (sphere, box, hex nut, random problems), for tests and bench/.
file(GLOB GRASP_SUPPORT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/support/*.cpp)
if(GRASP_SUPPORT_SOURCES)
  add_library(grasp_test_support STATIC ${GRASP_SUPPORT_SOURCES})
  target_include_directories(grasp_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  target_link_libraries(grasp_test_support PUBLIC grasp_core)
else()
  add_library(grasp_test_support INTERFACE)
  target_include_directories(grasp_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  target_link_libraries(grasp_test_support INTERFACE grasp_core)
endif()

if(GRASP_BUILD_PYTHON)
  # Debian's python3 (where python3-numpy and python3-pytest are), not another
  # python3 that comes first on PATH.
  if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the module is built for")
  endif()
  find_package(Python 3.8 REQUIRED COMPONENTS Interpreter Development.Module)
  find_package(pybind11 2.6 CONFIG REQUIRED)
  add_subdirectory(python)
endif()

if(GRASP_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  set(GRASP_TEST_SOURCES)
  foreach(stage IN LISTS GRASP_STAGES)
    file(GLOB stage_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/${stage}/*_test.cpp)
    list(APPEND GRASP_TEST_SOURCES ${stage_tests})
  endforeach()
  add_executable(grasp_tests ${GRASP_TEST_SOURCES})
  target_include_directories(grasp_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  # FCL (also in the library, for URDF hands): tests/reach/fcl_agreement_test.cpp checks that the
  # hand's collision tests decide like FCL's.
  target_link_libraries(grasp_tests PRIVATE grasp_test_support nlohmann_json::nlohmann_json
                        GTest::gtest GTest::gtest_main PkgConfig::MINIZIP fcl)
  target_compile_definitions(grasp_tests PRIVATE GRASP_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  gtest_discover_tests(grasp_tests DISCOVERY_TIMEOUT 60)
  # The allocation-counting tests replace the global operator new, which would
  # apply to every test in grasp_tests: they get an executable of their own.
  file(GLOB GRASP_ALLOC_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/alloc/*_test.cpp)
  add_executable(grasp_alloc_tests ${GRASP_ALLOC_TEST_SOURCES})
  target_link_libraries(grasp_alloc_tests PRIVATE grasp_test_support GTest::gtest GTest::gtest_main)
  gtest_discover_tests(grasp_alloc_tests DISCOVERY_TIMEOUT 60)

  # End-to-end tests of the executable: exit codes, messages, atomic output.
  foreach(cli solve plan batch batch_isolation options view export summary)
    add_test(NAME cli_${cli} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/cli/cli_${cli}_test.sh
             $<TARGET_FILE:grasp> ${CMAKE_CURRENT_SOURCE_DIR})
  endforeach()
  # The viewer's browser checks skip (77) only where Chromium is missing.
  set_tests_properties(cli_view PROPERTIES SKIP_RETURN_CODE 77)
  # The README's library example, built and run.
  add_executable(plan_api_example examples/plan_api.cpp)
  target_link_libraries(plan_api_example PRIVATE grasp_core nlohmann_json::nlohmann_json)
  add_test(NAME example_plan_api COMMAND plan_api_example ${CMAKE_CURRENT_SOURCE_DIR}/meshes/mug.obj)
  set_tests_properties(example_plan_api PROPERTIES PASS_REGULAR_EXPRESSION "best score 0\\.[0-9]+")
  if(GRASP_BUILD_PYTHON)
    # The Python module from the build tree (pytest), and its wheel installed into a
    # fresh virtual environment.
    add_test(NAME python COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider
             ${CMAKE_CURRENT_SOURCE_DIR}/tests/python)
    set_tests_properties(python PROPERTIES ENVIRONMENT
      "PYTHONPATH=${CMAKE_BINARY_DIR}/python;GRASP_EXE=$<TARGET_FILE:grasp>;GRASP_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}")
    add_test(NAME python_wheel COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/python/wheel_test.sh
             ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_BINARY_DIR})
    # The README's Python example (matplotlib, no display), on a bundled mesh.
    add_test(NAME example_plot_forces COMMAND ${Python_EXECUTABLE}
             ${CMAKE_CURRENT_SOURCE_DIR}/examples/plot_forces.py ${CMAKE_CURRENT_SOURCE_DIR}/meshes/mug.obj
             -o ${CMAKE_BINARY_DIR}/plot_forces_test.png)
    set_tests_properties(example_plot_forces PROPERTIES ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python"
      PASS_REGULAR_EXPRESSION "holds True.*sum of forces.*wrote")
    # The wheel build runs `cmake --build` on this tree: not beside another build step.
    set_tests_properties(python_wheel PROPERTIES RUN_SERIAL TRUE)
  endif()
  # Behaviour lock: byte-identical output (timings aside) for the examples,
  # meshes/, the YCB objects and every bad file in tests/data/.
  add_test(NAME golden COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/golden/check.sh
           $<TARGET_FILE:grasp> ${CMAKE_CURRENT_SOURCE_DIR})
endif()

if(GRASP_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_executable(grasp_bench bench/solve_bench.cpp bench/batch_bench.cpp)
  target_link_libraries(grasp_bench PRIVATE grasp_test_support benchmark::benchmark)
  # The independent grasp checker of bench/eval_grasps.sh.
  add_executable(grasp_check bench/grasp_check.cpp)
  target_link_libraries(grasp_check PRIVATE grasp_core nlohmann_json::nlohmann_json)
endif()
