find_package(benchmark REQUIRED)
file(GLOB SQUALL_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
if(SQUALL_BENCH_SOURCES)
  add_executable(squall_bench ${SQUALL_BENCH_SOURCES})
  target_link_libraries(squall_bench PRIVATE squall::squall squall_flags squall_threads benchmark::benchmark_main)
endif()

# Ranks over blocks: a plain MPI program (Google Benchmark's loop is not collective).
if(SQUALL_MPI)
  add_executable(squall_bench_mpi mpi/bench_mpi.cpp)
  target_link_libraries(squall_bench_mpi PRIVATE squall::squall squall_flags squall_threads squall_mpi)
endif()

# The M 0.9 steady-stall probe on the subsonic SST grid (README, "Subsonic grid").
add_executable(squall_sst_probe sst_m0p9_probe.cpp)
target_link_libraries(squall_sst_probe PRIVATE squall::squall squall_flags squall_threads)
