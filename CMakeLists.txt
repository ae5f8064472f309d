cmake_minimum_required(VERSION 3.18)
project(liggghts_rough VERSION 0.1 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_package(MPI REQUIRED COMPONENTS CXX)
find_path(LIGGGHTS_INCLUDE_DIR lammps.h PATH_SUFFIXES liggghts REQUIRED)
find_library(LIGGGHTS_LIBRARY liggghts REQUIRED)
find_program(LIGGGHTS_STOCK_EXECUTABLE liggghts REQUIRED)

include(cmake/LiggghtsShadowHeaders.cmake)
liggghts_shadow_headers(${LIGGGHTS_INCLUDE_DIR} ${CMAKE_BINARY_DIR}/liggghts_include)

# The force law: header only, no LIGGGHTS dependency (unit tests and postprocessors use it).
add_library(rough_law INTERFACE)
target_include_directories(rough_law INTERFACE ${CMAKE_SOURCE_DIR}/contact_models)

# The LIGGGHTS models and their registration in the run-time factories.
add_library(liggghts_rough_models SHARED contact_models/register_rough_models.cpp)
target_include_directories(liggghts_rough_models PUBLIC ${CMAKE_BINARY_DIR}/liggghts_include ${CMAKE_SOURCE_DIR}/contact_models)
target_link_libraries(liggghts_rough_models PUBLIC rough_law ${LIGGGHTS_LIBRARY} MPI::MPI_CXX)
# LIGGGHTS headers are not warning-clean; keep our own warnings visible elsewhere.
target_compile_options(liggghts_rough_models PRIVATE -w)

add_executable(liggghts-rough app/liggghts_rough_main.cpp)
target_link_libraries(liggghts-rough PRIVATE liggghts_rough_models)
# The executable calls into the models library only for -h; keep it linked so registration always runs.
target_link_options(liggghts-rough PRIVATE -Wl,--no-as-needed)
target_compile_options(liggghts-rough PRIVATE -w)

add_executable(rough-law postproc/rough_law_tool.cpp)
target_include_directories(rough-law PRIVATE ${CMAKE_SOURCE_DIR}/postproc)
target_link_libraries(rough-law PRIVATE rough_law)
target_compile_options(rough-law PRIVATE -Wall -Wextra)

add_executable(compare-dumps postproc/compare_dumps.cpp)
target_include_directories(compare-dumps PRIVATE ${CMAKE_SOURCE_DIR}/postproc)
target_compile_options(compare-dumps PRIVATE -Wall -Wextra)

add_executable(packing-state postproc/packing_state.cpp)
target_include_directories(packing-state PRIVATE ${CMAKE_SOURCE_DIR}/postproc)
target_compile_options(packing-state PRIVATE -Wall -Wextra)

# Wave postprocessors (FFTW for spectra and cross-correlation, gnuplot at run time for the PNG figures).
find_library(FFTW3_LIBRARY fftw3 REQUIRED)
find_path(FFTW3_INCLUDE_DIR fftw3.h REQUIRED)
foreach(tool wave-velocity wave-spectrum lattice-chain wave-plan force-distribution g0-table wave-signal-difference wave-energy)
  string(REPLACE "-" "_" source ${tool})
  add_executable(${tool} postproc/${source}.cpp)
  target_include_directories(${tool} PRIVATE ${CMAKE_SOURCE_DIR}/postproc ${FFTW3_INCLUDE_DIR})
  target_link_libraries(${tool} PRIVATE rough_law ${FFTW3_LIBRARY})
  target_compile_options(${tool} PRIVATE -Wall -Wextra)
endforeach()

# Critical time step from the system's highest eigenfrequency (Eigen + Spectra, header-only).
find_package(Eigen3 REQUIRED NO_MODULE)
find_path(SPECTRA_INCLUDE_DIR Spectra/SymEigsSolver.h REQUIRED)
add_executable(critical-timestep postproc/critical_timestep.cpp)
target_include_directories(critical-timestep PRIVATE ${CMAKE_SOURCE_DIR}/postproc ${SPECTRA_INCLUDE_DIR})
target_link_libraries(critical-timestep PRIVATE rough_law Eigen3::Eigen)
target_compile_options(critical-timestep PRIVATE -Wall -Wextra)

# The ParaView index of the snapshots, checked with VTK's own XML reader.
find_package(VTK REQUIRED COMPONENTS IOXML CommonCore CommonDataModel)
add_executable(vtk-series postproc/vtk_series.cpp)
target_include_directories(vtk-series PRIVATE ${CMAKE_SOURCE_DIR}/postproc)
target_link_libraries(vtk-series PRIVATE ${VTK_LIBRARIES})
target_compile_options(vtk-series PRIVATE -Wall -Wextra)

enable_testing()
add_subdirectory(tests)
