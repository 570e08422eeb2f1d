# Ranks over blocks: the tests run under mpirun (2 ranks, one thread each) when MPI is
# found; without MPI (SQUALL_MPI=OFF) there is nothing here to build.
if(NOT SQUALL_MPI)
  return()
endif()

# A doctest main between MPI_Init and MPI_Finalize (mpi_main.cpp), shared by the MPI tests.
add_library(squall_mpi_test_main STATIC mpi_main.cpp)
target_link_libraries(squall_mpi_test_main PUBLIC doctest::doctest squall::squall squall_flags squall_threads squall_mpi)
target_include_directories(squall_mpi_test_main PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)

# squall_mpi_test(NAME SOURCE RANKS n [LABELS ...]): run on n ranks with OMP_NUM_THREADS=1.
# Under the asan preset LeakSanitizer would report OpenMPI's allocations kept to exit:
# lsan_openmpi.supp names those libraries, and the slow unwinder gives the allocation
# stacks through them (the fast one stops at the first frame, in an unloaded component);
# squall's own allocations stay checked.
# --allow-run-as-root: CI containers run as root; --oversubscribe: more ranks than free cores.
set(squall_mpi_env "OMP_NUM_THREADS=1;LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan_openmpi.supp:fast_unwind_on_malloc=0")
function(squall_mpi_test name source)
  cmake_parse_arguments(ST "" "RANKS;TIMEOUT" "LABELS" ${ARGN})
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE squall_mpi_test_main)
  add_test(NAME ${name}
           COMMAND ${MPIEXEC_EXECUTABLE} --allow-run-as-root --oversubscribe ${MPIEXEC_NUMPROC_FLAG} ${ST_RANKS}
                   ${MPIEXEC_PREFLAGS} $<TARGET_FILE:${name}> ${MPIEXEC_POSTFLAGS}
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set(labels ${ST_LABELS})
  if(NOT labels)
    set(labels unit mpi)
  endif()
  set_tests_properties(${name} PROPERTIES LABELS "${labels}"
                       ENVIRONMENT "${squall_mpi_env}")
  if(ST_TIMEOUT)
    set_tests_properties(${name} PROPERTIES TIMEOUT ${ST_TIMEOUT})
  endif()
endfunction()

squall_mpi_test(test_mpi_solver test_mpi_solver.cpp RANKS 2 TIMEOUT 600)

# The program on 2 ranks against its serial run, and its bad-input exits.
if(TARGET squall_program)
  add_test(NAME program_mpi_ranks
           COMMAND ${CMAKE_COMMAND} -DSQUALL=$<TARGET_FILE:squall_program> -DMPIEXEC=${MPIEXEC_EXECUTABLE}
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/program_ranks_work
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/program_ranks.cmake)
  set_tests_properties(program_mpi_ranks PROPERTIES LABELS "program;mpi" TIMEOUT 900 ENVIRONMENT "${squall_mpi_env}")
endif()
