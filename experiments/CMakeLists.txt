# The footlab CLI: one file of commands per module (cli_<module>.cpp), the claims catalogue,
# `reproduce` with its report, and sweeps.
file(GLOB experiment_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM experiment_sources ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
get_property(module_libraries GLOBAL PROPERTY FOOTLAB_MODULE_LIBRARIES)
add_library(footlab_experiments STATIC ${experiment_sources})
target_include_directories(footlab_experiments PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(footlab_experiments PRIVATE -Wall -Wextra)
target_link_libraries(footlab_experiments PUBLIC ${module_libraries} CLI11::CLI11)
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
