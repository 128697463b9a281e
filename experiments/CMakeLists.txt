# The footlab CLI: one file of commands per module (cli_<module>.cpp), the claims catalogue,
# `reproduce` with its report, and sweeps.
# Two small libraries apart from the commands, so that the fuzz targets link only what their
# reader needs: footlab_experiments_core, the sweep engine and the readers shared by the
# commands (runs.jsonl, points files), on support alone; footlab_experiments_catalog, the
# experiments a sweep runs (sweep configs are checked against them).
function(footlab_experiments_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS" ${ARGN})
  list(TRANSFORM ARG_SOURCES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
  add_library(${name} STATIC ${ARG_SOURCES})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR})
  target_compile_options(${name} PRIVATE -Wall -Wextra)
  target_link_libraries(${name} PUBLIC ${ARG_DEPENDS})
  set_target_properties(${name} PROPERTIES POSITION_INDEPENDENT_CODE ${FOOTLAB_PYTHON})
endfunction()
footlab_experiments_library(footlab_experiments_core SOURCES sweep.cpp cli_common.cpp
                            DEPENDS footlab_support CLI11::CLI11)
footlab_experiments_library(footlab_experiments_catalog SOURCES experiment_catalog.cpp
                            DEPENDS footlab_experiments_core footlab_bounds footlab_reductions)

file(GLOB experiment_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM experiment_sources ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp ${CMAKE_CURRENT_SOURCE_DIR}/sweep.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/cli_common.cpp ${CMAKE_CURRENT_SOURCE_DIR}/experiment_catalog.cpp)
get_property(module_libraries GLOBAL PROPERTY FOOTLAB_MODULE_LIBRARIES)
footlab_experiments_library(footlab_experiments SOURCES
                            DEPENDS footlab_experiments_catalog ${module_libraries} CLI11::CLI11)
target_sources(footlab_experiments PRIVATE ${experiment_sources})
# MPI is optional: without it, `mpirun ... footlab sweep` is refused with one line.
if(MPI_CXX_FOUND)
  target_link_libraries(footlab_experiments PRIVATE MPI::MPI_CXX)
  target_compile_definitions(footlab_experiments PRIVATE FOOTLAB_HAVE_MPI)
endif()

add_executable(footlab main.cpp)
target_compile_options(footlab PRIVATE -Wall -Wextra)
target_link_libraries(footlab PRIVATE footlab_experiments)
# build/footlab, the path that the README, the Makefile and the tour use.
set_target_properties(footlab PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
