# footlab: executable science for "Footstep Planning for Humanoid Robots".
# Layout and conventions: see README.md and docs/architecture.md.
cmake_minimum_required(VERSION 3.22)
project(footlab LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(FOOTLAB_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(FOOTLAB_TESTS "Build the GoogleTest suites" ON)
option(FOOTLAB_BENCH "Build the Google Benchmark binaries" ON)
option(FOOTLAB_FUZZ "Build libFuzzer binaries of the fuzz targets (clang; with ASan and UBSan)" OFF)
option(FOOTLAB_PYTHON "Build the footlab Python module (pybind11) into build/python" ON)

find_program(FOOTLAB_CCACHE ccache)
if(FOOTLAB_CCACHE)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${FOOTLAB_CCACHE})
endif()

if(FOOTLAB_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "footlab: FOOTLAB_FUZZ needs clang (libFuzzer): configure with CXX=clang++, as `make fuzz` does")
  endif()
  set(FOOTLAB_SANITIZE ON)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
if(FOOTLAB_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

include(cmake/FootlabDependencies.cmake)
include(cmake/FootlabModule.cmake)

# Modules, left to right: no module includes a header of a module to its right.
add_subdirectory(support)
add_subdirectory(automata)
add_subdirectory(geometry)
add_subdirectory(bounds)
add_subdirectory(reductions)
add_subdirectory(planners)
add_subdirectory(experiments)

if(FOOTLAB_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
# After enable_testing(): the module's pytest suite is a CTest test.
if(FOOTLAB_PYTHON)
  add_subdirectory(python)
endif()
if(FOOTLAB_BENCH)
  add_subdirectory(bench)
endif()
