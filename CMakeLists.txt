cmake_minimum_required(VERSION 3.20)
project(squall VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Gust response of aircraft with Navier-Stokes aerodynamics")

# Header-only library, like Eigen and xsimd: an INTERFACE target with install/export.
set(SQUALL_TOP_LEVEL OFF)
if(CMAKE_CURRENT_SOURCE_DIR STREQUAL CMAKE_SOURCE_DIR)
  set(SQUALL_TOP_LEVEL ON)
endif()

option(SQUALL_BUILD_TESTS "Build the tests" ${SQUALL_TOP_LEVEL})
option(SQUALL_BUILD_BENCH "Build the benchmarks" ${SQUALL_TOP_LEVEL})
option(SQUALL_BUILD_PROGRAM "Build the squall program" ${SQUALL_TOP_LEVEL})
option(SQUALL_NATIVE "Compile the program, tests and benchmarks with -march=native" OFF)
option(SQUALL_WERROR "Treat warnings as errors" OFF)
option(SQUALL_BUILD_FUZZ "Build the libFuzzer targets (clang only; needs the program's headers)" OFF)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(xtl REQUIRED)
find_package(xsimd 8.1 REQUIRED)

include(GNUInstallDirs)
add_library(squall INTERFACE)
add_library(squall::squall ALIAS squall)
target_compile_features(squall INTERFACE cxx_std_20)
target_include_directories(squall INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(squall INTERFACE Eigen3::Eigen xsimd)

include(CMakePackageConfigHelpers)
install(TARGETS squall EXPORT squallTargets)
install(DIRECTORY include/squall DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT squallTargets NAMESPACE squall:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/squall)
configure_package_config_file(cmake/squallConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/squallConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/squall)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/squallConfigVersion.cmake
  COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/squallConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/squallConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/squall)

if(SQUALL_TOP_LEVEL)
  # Flags for the project's own executables only; users of the headers choose theirs.
  add_library(squall_flags INTERFACE)
  target_compile_options(squall_flags INTERFACE -Wall -Wextra -Wpedantic
    $<$<BOOL:${SQUALL_WERROR}>:-Werror>
    $<IF:$<BOOL:${SQUALL_NATIVE}>,-march=native,-march=x86-64-v3>)
  # Complex division (the complex-step runs' std::complex<double> scalar paths: the
  # sweeps' recursion, the boundary conditions) inline by Smith's algorithm instead of a
  # call to libgcc's __divdc3, whose C99 Annex G recovery of infinite and NaN operands a
  # flow solution never needs (a NaN is a divergence, solver/steady_solver.hpp). Same
  # range reduction, so the same accuracy; 5-7 % of a complex-step iteration
  # (bench/README.md, session 10). GCC only (clang 14 has no such flag).
  include(CheckCXXCompilerFlag)
  check_cxx_compiler_flag(-fcx-fortran-rules SQUALL_HAS_CX_FORTRAN_RULES)
  if(SQUALL_HAS_CX_FORTRAN_RULES)
    target_compile_options(squall_flags INTERFACE -fcx-fortran-rules)
  endif()
  # GCC 12 warns falsely about std::string concatenation at -O2/-O3 (-Wrestrict inside
  # libstdc++'s char_traits; GCC PR 105329 and 105651, fixed in GCC 13).
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    target_compile_options(squall_flags INTERFACE -Wno-restrict)
    # With -march=native on an AVX-512 machine GCC 12's own intrinsics headers warn
    # about their _mm512_undefined_pd() self-initialisation wherever xsimd's AVX-512
    # sqrt, gather or permute is inlined (GCC PR 105593; 182 warnings in one bench
    # build). Off for the native build only: the default x86-64-v3 build and CI keep them.
    if(SQUALL_NATIVE)
      target_compile_options(squall_flags INTERFACE -Wno-uninitialized -Wno-maybe-uninitialized)
    endif()
  endif()
  # Threads over blocks (core/parallel.hpp) for the project's program, tests and
  # benchmarks. Optional: without OpenMP the same headers compile to serial loops (the
  # header-alone check, tests/CMakeLists.txt, builds them so).
  # CGNS grids and solutions (io/cgns.hpp, solver/cgns_output.hpp) for the program and
  # tests. Optional: without libcgns every other header works and the program reads
  # PLOT3D only (a .cgns grid is then refused with a message saying so).
  list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
  find_package(CGNS QUIET)
  option(SQUALL_CGNS "Read CGNS grids and write CGNS solutions (needs libcgns with HDF5)" ${CGNS_FOUND})
  add_library(squall_cgns INTERFACE)
  if(SQUALL_CGNS)
    if(NOT CGNS_FOUND)
      message(FATAL_ERROR "SQUALL_CGNS=ON but libcgns was not found (Debian: libcgns-dev)")
    endif()
    target_link_libraries(squall_cgns INTERFACE CGNS::CGNS)
    target_compile_definitions(squall_cgns INTERFACE SQUALL_HAS_CGNS=1)
  else()
    message(STATUS "squall: CGNS support off (libcgns not found or SQUALL_CGNS=OFF)")
  endif()
  option(SQUALL_OPENMP "Use OpenMP threads in the program, tests and benchmarks" ON)
  add_library(squall_threads INTERFACE)
  if(SQUALL_OPENMP)
    find_package(OpenMP COMPONENTS CXX)
    if(OpenMP_CXX_FOUND)
      target_link_libraries(squall_threads INTERFACE OpenMP::OpenMP_CXX)
    else()
      message(STATUS "squall: OpenMP not found, the program runs on one thread")
    endif()
  endif()
  # Ranks over blocks (mpi/mpi_comm.hpp) for the program, tests and benchmarks. Optional:
  # OFF (or no MPI found) builds and tests everything else; only squall/mpi/ needs <mpi.h>.
  find_package(MPI COMPONENTS CXX QUIET)
  option(SQUALL_MPI "Use MPI ranks over blocks in the program, tests and benchmarks" ${MPI_CXX_FOUND})
  add_library(squall_mpi INTERFACE)
  if(SQUALL_MPI)
    if(NOT MPI_CXX_FOUND)
      message(FATAL_ERROR "SQUALL_MPI=ON but no MPI was found (Debian: libopenmpi-dev openmpi-bin)")
    endif()
    target_link_libraries(squall_mpi INTERFACE MPI::MPI_CXX)
    target_compile_definitions(squall_mpi INTERFACE SQUALL_HAVE_MPI=1)
    message(STATUS "squall: MPI found (${MPIEXEC_EXECUTABLE}), ranks over blocks enabled")
  endif()
endif()

if(SQUALL_BUILD_PROGRAM)
  add_subdirectory(examples)
endif()
if(SQUALL_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SQUALL_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(SQUALL_BUILD_FUZZ)
  if(NOT SQUALL_BUILD_PROGRAM)
    message(FATAL_ERROR "SQUALL_BUILD_FUZZ needs SQUALL_BUILD_PROGRAM (the case parser is the program's)")
  endif()
  add_subdirectory(tests/fuzz)
endif()
