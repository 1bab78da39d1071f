cmake_minimum_required(VERSION 3.18)
project(dp3d_lmp_plugins LANGUAGES CXX)

# The wheel's LAMMPSConfig.cmake resolves its paths one directory too high
# (notes/lammps_22Jul2025.md, section 11), so the pinned wheel and the mpich
# wheel are located through Python instead, without importing lammps.
find_package(Python COMPONENTS Interpreter REQUIRED)
execute_process(
  COMMAND "${Python_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/lammps_plugins/locate_wheels.py"
  OUTPUT_VARIABLE DP3D_WHEEL_PATHS
  RESULT_VARIABLE DP3D_LOCATE_RC
  OUTPUT_STRIP_TRAILING_WHITESPACE)
if(NOT DP3D_LOCATE_RC EQUAL 0)
  message(FATAL_ERROR "dp3d-lmp: could not locate the lammps and mpich wheels: ${DP3D_WHEEL_PATHS}")
endif()
list(GET DP3D_WHEEL_PATHS 0 LAMMPS_INCLUDE_DIR)
list(GET DP3D_WHEEL_PATHS 1 MPI_INCLUDE_DIR)
message(STATUS "dp3d-lmp: LAMMPS headers in ${LAMMPS_INCLUDE_DIR}")
message(STATUS "dp3d-lmp: MPI headers in ${MPI_INCLUDE_DIR}")

# lmp->version of the pinned wheel lammps==2025.7.22.4.0
set(DP3D_LAMMPS_VERSION "22 Jul 2025" CACHE STRING "LAMMPS version the plugin is built for")

add_subdirectory(lammps_plugins)
