# The footlab Python module (pybind11): build/python/footlab.<abi>.so and its type stub, a thin
# skin over the module libraries, one binding file per module (docs/python.md).
file(GLOB python_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
pybind11_add_module(footlab_python MODULE NO_EXTRAS ${python_sources})
target_compile_options(footlab_python PRIVATE -Wall -Wextra)
target_link_libraries(footlab_python PRIVATE footlab_experiments)
set_target_properties(footlab_python PROPERTIES OUTPUT_NAME footlab
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)
add_custom_command(TARGET footlab_python POST_BUILD
                   COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/footlab.pyi
                           ${CMAKE_BINARY_DIR}/python/footlab.pyi)

# The pytest suite (tests/python), one CTest test, when the interpreter has NumPy and pytest.
if(FOOTLAB_TESTS)
  execute_process(COMMAND ${Python3_EXECUTABLE} -c "import numpy, pytest"
                  RESULT_VARIABLE footlab_python_test_modules OUTPUT_QUIET ERROR_QUIET)
  if(footlab_python_test_modules EQUAL 0)
    add_test(NAME python_bindings
             COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/tests/python)
    set_tests_properties(python_bindings PROPERTIES TIMEOUT 2400 ENVIRONMENT
      "PYTHONPATH=${CMAKE_BINARY_DIR}/python;FOOTLAB_CLI=$<TARGET_FILE:footlab>;FOOTLAB_SOURCE_DIR=${PROJECT_SOURCE_DIR};MPLBACKEND=Agg")
  else()
    message(STATUS "footlab: Python tests off: ${Python3_EXECUTABLE} lacks numpy or pytest (python3-numpy, python3-pytest)")
  endif()
endif()
