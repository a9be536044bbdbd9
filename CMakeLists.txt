cmake_minimum_required(VERSION 3.25)
project(toorad VERSION 0.1.0 LANGUAGES CXX
  DESCRIPTION "Header-only planner for robot-assisted dressing (TOORAD)")

# GNUInstallDirs must come before the first use of CMAKE_INSTALL_INCLUDEDIR (see README, Packaging).
include(GNUInstallDirs)

option(TOORAD_BUILD_TESTS "Build the test suite" ${PROJECT_IS_TOP_LEVEL})
option(TOORAD_BUILD_EXAMPLES "Build the example programs" ${PROJECT_IS_TOP_LEVEL})
option(TOORAD_BUILD_BENCHMARKS "Build the Google Benchmark programs (needs libbenchmark-dev)" ${PROJECT_IS_TOP_LEVEL})
option(TOORAD_INSTALL "Generate install rules" ${PROJECT_IS_TOP_LEVEL})

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(fcl 0.7 REQUIRED)      # Debian 12 exports the plain target `fcl`
find_package(ccd REQUIRED)          # no version: Debian's 2.1 config reports 2.0
find_package(nlohmann_json 3.10 REQUIRED)  # profiles and plans (io/)
include(cmake/tooradFclShim.cmake)  # provides fcl::fcl

add_library(toorad INTERFACE)
add_library(toorad::toorad ALIAS toorad)
target_compile_features(toorad INTERFACE cxx_std_17)
target_include_directories(toorad INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(toorad INTERFACE Eigen3::Eigen fcl::fcl ccd nlohmann_json::nlohmann_json)
# Never put -march=native (or any ISA flag) on the interface: Eigen types must have the same
# alignment in every library that shares them.

# toorad::urdf: robots read from URDF files (include/toorad/urdf/), the one part that links compiled
# libraries (liburdfdom, assimp). Only a user who loads URDFs links it; toorad::toorad stays free of it.
option(TOORAD_WITH_URDF "Provide toorad::urdf (needs liburdfdom-dev)" ON)
if(TOORAD_WITH_URDF)
  find_package(urdfdom CONFIG QUIET)
  find_package(assimp CONFIG QUIET)  # collision meshes (OBJ, STL, ...)
  if(NOT urdfdom_FOUND OR NOT assimp_FOUND)
    message(FATAL_ERROR "toorad: liburdfdom or assimp not found (Debian: apt-get install liburdfdom-dev "
                        "libassimp-dev); or configure with -DTOORAD_WITH_URDF=OFF to build without toorad::urdf")
  endif()
  add_library(toorad_urdf INTERFACE)
  add_library(toorad::urdf ALIAS toorad_urdf)
  set_target_properties(toorad_urdf PROPERTIES EXPORT_NAME urdf)
  target_link_libraries(toorad_urdf INTERFACE toorad urdfdom::urdfdom_model assimp::assimp)
endif()

# toorad::mpi: work spread over MPI ranks (include/toorad/mpi/; label_configurations under mpirun).
# Off unless asked for; the release preset asks (docs/cluster.md).
option(TOORAD_WITH_MPI "Provide toorad::mpi (needs an MPI library: Debian libopenmpi-dev)" OFF)
if(TOORAD_WITH_MPI)
  find_package(MPI COMPONENTS CXX QUIET)
  if(NOT MPI_CXX_FOUND)
    message(FATAL_ERROR "toorad: no MPI found (Debian: apt-get install openmpi-bin libopenmpi-dev); or configure "
                        "with -DTOORAD_WITH_MPI=OFF")
  endif()
  add_library(toorad_mpi INTERFACE)
  add_library(toorad::mpi ALIAS toorad_mpi)
  set_target_properties(toorad_mpi PROPERTIES EXPORT_NAME mpi)
  target_link_libraries(toorad_mpi INTERFACE toorad MPI::MPI_CXX)
  # How the tests start ranks: Open MPI needs --oversubscribe for more ranks than cores, and
  # --allow-run-as-root where CI runs as root.
  set(TOORAD_MPIEXEC ${MPIEXEC_EXECUTABLE} ${MPIEXEC_PREFLAGS})
  execute_process(COMMAND ${MPIEXEC_EXECUTABLE} --version OUTPUT_VARIABLE _toorad_mpiexec_version ERROR_QUIET)
  if(_toorad_mpiexec_version MATCHES "Open MPI|OpenRTE|open-mpi")
    list(APPEND TOORAD_MPIEXEC --oversubscribe --allow-run-as-root)
  endif()
endif()

if(TOORAD_INSTALL)
  include(CMakePackageConfigHelpers)
  set(TOORAD_CMAKE_DIR ${CMAKE_INSTALL_DATADIR}/cmake/toorad)
  install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(TARGETS toorad EXPORT tooradTargets)
  if(TOORAD_WITH_URDF)
    install(TARGETS toorad_urdf EXPORT tooradTargets)
  endif()
  if(TOORAD_WITH_MPI)
    install(TARGETS toorad_mpi EXPORT tooradTargets)
  endif()
  install(EXPORT tooradTargets NAMESPACE toorad:: DESTINATION ${TOORAD_CMAKE_DIR})
  configure_package_config_file(cmake/tooradConfig.cmake.in
    ${PROJECT_BINARY_DIR}/tooradConfig.cmake INSTALL_DESTINATION ${TOORAD_CMAKE_DIR})
  # 0.x: a minor version bump may break the API.
  write_basic_package_version_file(${PROJECT_BINARY_DIR}/tooradConfigVersion.cmake
    COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
  install(FILES ${PROJECT_BINARY_DIR}/tooradConfig.cmake
    ${PROJECT_BINARY_DIR}/tooradConfigVersion.cmake cmake/tooradFclShim.cmake
    DESTINATION ${TOORAD_CMAKE_DIR})
  configure_file(cmake/toorad.pc.in ${PROJECT_BINARY_DIR}/toorad.pc @ONLY)
  install(FILES ${PROJECT_BINARY_DIR}/toorad.pc DESTINATION ${CMAKE_INSTALL_DATADIR}/pkgconfig)
endif()

if(TOORAD_BUILD_TESTS OR TOORAD_BUILD_EXAMPLES OR TOORAD_BUILD_BENCHMARKS)
  include(cmake/tooradWarnings.cmake)
endif()
if(TOORAD_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(TOORAD_BUILD_EXAMPLES)
  if(NOT TOORAD_BUILD_TESTS)
    enable_testing()
  endif()
  add_subdirectory(examples)
endif()
if(TOORAD_BUILD_BENCHMARKS)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(bench)
  else()
    message(STATUS "toorad: Google Benchmark not found, benchmarks are not built")
  endif()
endif()
