# footlab_module(NAME DIR [DEPENDS targets...])
# One static library per module folder: every *.cpp of the folder (not of its sub-folders),
# compiled with the project's warnings. Headers are included from the repository root.
function(footlab_module name)
  cmake_parse_arguments(ARG "" "" "DEPENDS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
  if(NOT sources)
    message(STATUS "footlab: module ${name} has no sources yet")
    return()
  endif()
  add_library(footlab_${name} STATIC ${sources})
  target_include_directories(footlab_${name} PUBLIC ${PROJECT_SOURCE_DIR})
  target_compile_options(footlab_${name} PRIVATE -Wall -Wextra)
  target_link_libraries(footlab_${name} PUBLIC ${ARG_DEPENDS})
  # The Python module (a shared object) links the module libraries: position-independent code.
  set_target_properties(footlab_${name} PROPERTIES POSITION_INDEPENDENT_CODE ${FOOTLAB_PYTHON})
  set_property(GLOBAL APPEND PROPERTY FOOTLAB_MODULE_LIBRARIES footlab_${name})
endfunction()

# footlab_test_suite(MODULE [DEPENDS targets...]): tests/<module>/*.cpp -> one GoogleTest binary.
function(footlab_test_suite module)
  cmake_parse_arguments(ARG "" "" "DEPENDS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/*.cpp)
  if(NOT sources)
    return()
  endif()
  string(REPLACE "/" "_" tname "test_${module}")
  add_executable(${tname} ${sources})
  target_compile_options(${tname} PRIVATE -Wall -Wextra)
  target_link_libraries(${tname} PRIVATE ${ARG_DEPENDS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${tname} PRIVATE
    FOOTLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    FOOTLAB_CLI="$<TARGET_FILE:footlab>")
  set_target_properties(${tname} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  add_dependencies(${tname} footlab)
  gtest_discover_tests(${tname} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)
endfunction()

# footlab_benchmark(MODULE [DEPENDS targets...]): bench/<module>/*.cpp -> one Google Benchmark binary.
function(footlab_benchmark module)
  cmake_parse_arguments(ARG "" "" "DEPENDS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/*.cpp)
  if(NOT sources)
    return()
  endif()
  string(REPLACE "/" "_" bname "bench_${module}")
  add_executable(${bname} ${sources} ${PROJECT_SOURCE_DIR}/bench/main.cpp)
  target_compile_options(${bname} PRIVATE -Wall -Wextra)
  target_link_libraries(${bname} PRIVATE ${ARG_DEPENDS} footlab_support benchmark::benchmark)
  set_target_properties(${bname} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
endfunction()

