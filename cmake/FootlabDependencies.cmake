# Every dependency comes from a Debian package installed by scripts/install-deps.sh.
# When one is missing, configuration stops with the package to install.
include(FindPkgConfig)

macro(footlab_missing what package)
  message(FATAL_ERROR
    "footlab: ${what} not found. Install the Debian package '${package}' "
    "(scripts/install-deps.sh installs every dependency).")
endmacro()

macro(footlab_find_package name package)
  find_package(${name} ${ARGN} QUIET)
  if(NOT ${name}_FOUND)
    footlab_missing(${name} ${package})
  endif()
endmacro()

macro(footlab_pkg_config target module package)
  pkg_check_modules(${target} QUIET IMPORTED_TARGET ${module})
  if(NOT ${target}_FOUND)
    footlab_missing(${module} ${package})
  endif()
endmacro()

find_package(PkgConfig QUIET)
if(NOT PkgConfig_FOUND)
  footlab_missing(pkg-config pkg-config)
endif()
find_package(Threads REQUIRED)

# CGAL first: its own FindGMP/FindMPFR read variables that our pkg-config checks below would set.
set(CGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE TRUE)
footlab_find_package(CGAL libcgal-dev)

footlab_find_package(Eigen3 libeigen3-dev NO_MODULE)
footlab_find_package(Boost libboost-dev)
footlab_find_package(nlohmann_json nlohmann-json3-dev)
footlab_find_package(CLI11 libcli11-dev)
footlab_find_package(yaml-cpp libyaml-cpp-dev)
footlab_find_package(GTest libgtest-dev)
footlab_find_package(benchmark libbenchmark-dev)
footlab_pkg_config(GMP gmpxx libgmp-dev)
footlab_pkg_config(MPFR mpfr libmpfr-dev)
footlab_pkg_config(CAIRO cairo libcairo2-dev)
footlab_pkg_config(IPOPT ipopt coinor-libipopt-dev)
footlab_pkg_config(Z3 z3 libz3-dev)
footlab_pkg_config(FCL fcl libfcl-dev)
footlab_pkg_config(OMPL ompl libompl-dev)
footlab_pkg_config(SQLITE3 sqlite3 libsqlite3-dev)
footlab_pkg_config(MUPARSER muparser libmuparser-dev)
footlab_find_package(TinyGLTF libtinygltf-dev)

# three.js r111 and its GLTFLoader/OrbitControls (libjs-three): inlined into the viewer page.
find_path(THREEJS_DIR three.min.js PATHS /usr/share/javascript/three NO_DEFAULT_PATH)
if(NOT THREEJS_DIR OR NOT EXISTS "${THREEJS_DIR}/examples/js/loaders/GLTFLoader.js"
   OR NOT EXISTS "${THREEJS_DIR}/examples/js/controls/OrbitControls.js")
  footlab_missing(three.js libjs-three)
endif()


find_path(NANOFLANN_INCLUDE nanoflann.hpp)
if(NOT NANOFLANN_INCLUDE)
  footlab_missing(nanoflann libnanoflann-dev)
endif()

find_path(CADICAL_INCLUDE cadical.hpp)
find_library(CADICAL_LIBRARY NAMES libcadical.a cadical)
if(NOT CADICAL_INCLUDE OR NOT CADICAL_LIBRARY)
  footlab_missing(CaDiCaL libcadical-dev)
endif()
add_library(footlab_cadical INTERFACE)
target_include_directories(footlab_cadical INTERFACE ${CADICAL_INCLUDE})
target_link_libraries(footlab_cadical INTERFACE ${CADICAL_LIBRARY})

if(yaml-cpp_FOUND AND NOT TARGET yaml-cpp::yaml-cpp)
  add_library(yaml-cpp::yaml-cpp ALIAS yaml-cpp)
endif()
include(GoogleTest)
footlab_pkg_config(LIBXML2 libxml-2.0 libxml2-dev)

# Optional: OpenMPI (libopenmpi-dev, openmpi-bin) distributes sweeps over the ranks of mpirun.
# footlab uses MPI's C interface from C++: no C++ bindings (MPI_CXX_SKIP_MPICXX).
set(MPI_CXX_SKIP_MPICXX ON)
find_package(MPI QUIET COMPONENTS CXX)
if(MPI_CXX_FOUND)
  message(STATUS "footlab: MPI found (${MPI_CXX_LIBRARIES}): sweeps run under mpirun")
else()
  message(STATUS "footlab: MPI not found: `mpirun footlab sweep` will be refused (install libopenmpi-dev)")
endif()

# DART 6.12 (libdart-dev): the rigid-body simulation of planners/simulation (`footlab simulate`).
# Only that module links it; its headers stay inside planners/simulation's .cpp files.
find_package(DART 6.12 CONFIG QUIET COMPONENTS dart)
if(NOT DART_FOUND)
  footlab_missing("DART 6.12 (rigid-body simulation, planners/simulation)" libdart-dev)
endif()
message(STATUS "footlab: DART ${DART_VERSION} found: `footlab simulate` runs walks in a rigid-body simulation")

# Optional: the Python module (python3-dev, pybind11-dev; python3-numpy and python3-pytest for its
# tests). Debian's interpreter by default, the one its python3-* packages install for (an
# interpreter earlier on PATH, pyenv's or conda's, lacks them): -DPython3_EXECUTABLE=... to change.
# Without Python or pybind11 the module is off, with one line.
if(FOOTLAB_PYTHON)
  if(NOT Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python3 QUIET COMPONENTS Interpreter Development.Module)
  if(Python3_FOUND)
    set(PYBIND11_FINDPYTHON ON)
    find_package(pybind11 CONFIG QUIET)
  endif()
  if(Python3_FOUND AND pybind11_FOUND)
    message(STATUS "footlab: Python module on (${Python3_EXECUTABLE}, pybind11 ${pybind11_VERSION}): build/python")
  else()
    message(STATUS "footlab: Python module off: python3-dev or pybind11-dev missing (scripts/install-deps.sh installs them)")
    set(FOOTLAB_PYTHON OFF)
  endif()
endif()
