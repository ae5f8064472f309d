cmake_minimum_required(VERSION 3.18)
project(liggghts_rough VERSION 0.5 LANGUAGES CXX)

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
# (Boost.Math, header-only: the normal quantile of the roughness distribution, roughness_types.h)
find_package(Boost REQUIRED)
add_library(rough_law INTERFACE)
target_include_directories(rough_law INTERFACE ${CMAKE_SOURCE_DIR}/contact_models)
target_link_libraries(rough_law INTERFACE Boost::headers)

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

# Engine-free library of the tools (postproc/lib: readers, waves, packings, study files and manifests)
# and the one material (contact_models/material.h). The paper's numbers live in studies/paper.toml only;
# tools read a study file or a manifest, and fall back to the paper's study file.
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_library(FFTW3_LIBRARY fftw3 REQUIRED)
find_path(FFTW3_INCLUDE_DIR fftw3.h REQUIRED)
add_library(liggghts_rough_lib INTERFACE)
target_include_directories(liggghts_rough_lib INTERFACE ${CMAKE_SOURCE_DIR}/postproc/lib ${FFTW3_INCLUDE_DIR})
target_link_libraries(liggghts_rough_lib INTERFACE rough_law tomlplusplus::tomlplusplus CLI11::CLI11 ${FFTW3_LIBRARY})
target_compile_definitions(liggghts_rough_lib INTERFACE
  LIGGGHTS_ROUGH_DEFAULT_STUDY="${CMAKE_SOURCE_DIR}/studies/paper.toml"
  LIGGGHTS_ROUGH_VERSION="${PROJECT_VERSION}")

# One executable per postproc/tools/<name>.cpp, named after it (underscores as dashes). Figures: gnuplot
# at run time (PNG), never through a shell.
foreach(tool rough-law compare-dumps packing-state wave-spectrum lattice-chain wave-plan
             force-distribution g0-table wave-signal-difference wave-energy study-plan velocity-compare state-table
             paper-figures study-conclusions run-times realisation-spread results-compare wave-phase wave-sweep
             roughness-types grading-curve fit-compare bench-figures)
  string(REPLACE "-" "_" source ${tool})
  add_executable(${tool} postproc/tools/${source}.cpp)
  target_link_libraries(${tool} PRIVATE liggghts_rough_lib)
  target_compile_options(${tool} PRIVATE -Wall -Wextra)
endforeach()

# Critical time step from the system's highest eigenfrequency (Eigen + Spectra, header-only).
find_package(Eigen3 REQUIRED NO_MODULE)
find_path(SPECTRA_INCLUDE_DIR Spectra/SymEigsSolver.h REQUIRED)
add_executable(critical-timestep postproc/tools/critical_timestep.cpp)
target_include_directories(critical-timestep PRIVATE ${SPECTRA_INCLUDE_DIR})
target_link_libraries(critical-timestep PRIVATE liggghts_rough_lib Eigen3::Eigen)
target_compile_options(critical-timestep PRIVATE -Wall -Wextra)
# V_S's stress exponents over the waves of several polarisations (a least-squares fit with Eigen).
add_executable(wave-directions postproc/tools/wave_directions.cpp)
target_link_libraries(wave-directions PRIVATE liggghts_rough_lib Eigen3::Eigen)
target_compile_options(wave-directions PRIVATE -Wall -Wextra)

# The tools that read or render VTK: vtk-series (the ParaView index of a run's snapshots, checked with
# VTK's XML reader), wave-velocity (also --series: V,dL/dt from the snapshots of any LIGGGHTS run),
# paraview-state (the ParaView state of a run, scripts/paraview.sh), wave-snapshots (the wavefront in
# the report, rendered by VTK through OpenGL on an X display) and image-check (whether a rendered
# picture shows a coloured sample).
find_package(VTK REQUIRED COMPONENTS IOXML IOXMLParser IOImage CommonCore CommonDataModel
  CommonColor FiltersSources RenderingCore RenderingOpenGL2 RenderingFreeType RenderingAnnotation)
foreach(tool vtk-series wave-velocity paraview-state wave-snapshots image-check)
  string(REPLACE "-" "_" source ${tool})
  add_executable(${tool} postproc/tools/${source}.cpp)
  target_link_libraries(${tool} PRIVATE liggghts_rough_lib ${VTK_LIBRARIES})
  target_compile_options(${tool} PRIVATE -Wall -Wextra)
endforeach()
vtk_module_autoinit(TARGETS wave-snapshots MODULES ${VTK_LIBRARIES})

# The paper's material as a LIGGGHTS include for the decks that tests run by hand (contact decks):
# written from studies/paper.toml by the planner, so no deck carries a material number.
add_custom_command(OUTPUT ${CMAKE_BINARY_DIR}/paper_material.liggghts
  COMMAND study-plan material ${CMAKE_SOURCE_DIR}/studies/paper.toml --out ${CMAKE_BINARY_DIR}/paper_material.liggghts
  DEPENDS study-plan ${CMAKE_SOURCE_DIR}/studies/paper.toml)
add_custom_target(paper_material ALL DEPENDS ${CMAKE_BINARY_DIR}/paper_material.liggghts)

enable_testing()
add_subdirectory(tests)
