# Tests of the squall program (examples/squall): headers in-process, then the built
# executable's exit statuses.
if(NOT TARGET squall_program)
  return()
endif()
find_package(tomlplusplus REQUIRED)

foreach(t test_case_config test_case_checks test_json_writer test_csv_writer test_atomic_file test_plot test_cli test_restart
          test_wall_output test_case_gust test_gust_direction test_cla_mach test_cla_unsteady test_grid_split
          test_modal_run test_snapshots_sweep test_plate_run test_diverged)
  squall_test(${t} ${t}.cpp LABELS unit program)
  target_link_libraries(${t} PRIVATE squall_commands tomlplusplus::tomlplusplus)
endforeach()

if(SQUALL_CGNS)  # runs on CGNS grids (examples/squall/cgns_case.hpp)
  squall_test(test_cgns_case test_cgns_case.cpp LABELS unit program)
  find_program(SQUALL_CGNSCHECK_EXE cgnscheck)  # Debian cgns-convert
  target_link_libraries(test_cgns_case PRIVATE squall_commands tomlplusplus::tomlplusplus squall_cgns)
  target_compile_definitions(test_cgns_case PRIVATE SQUALL_CGNSCHECK="${SQUALL_CGNSCHECK_EXE}")
endif()

if(SQUALL_CGNS)
  squall_test(test_cgns_fuzz test_cgns_fuzz.cpp LABELS unit program)
  target_link_libraries(test_cgns_fuzz PRIVATE squall_program_headers tomlplusplus::tomlplusplus squall_cgns)
  target_compile_definitions(test_cgns_fuzz PRIVATE SQUALL_FUZZ_DIR="${PROJECT_SOURCE_DIR}/tests/fuzz")
endif()
squall_test(test_fuzz_regressions test_fuzz_regressions.cpp LABELS unit program)
target_link_libraries(test_fuzz_regressions PRIVATE squall_program_headers tomlplusplus::tomlplusplus)
target_compile_definitions(test_fuzz_regressions PRIVATE SQUALL_FUZZ_DIR="${PROJECT_SOURCE_DIR}/tests/fuzz")

# libFuzzer (clang) on the PLOT3D reader, the case parser, the modes-file parser and (with
# libcgns) the CGNS reader, a million inputs or 1000 s each, in a scratch clang build
# (tests/fuzz/run_fuzz.cmake). Slow: not in the CI default set.
find_program(SQUALL_CLANGXX NAMES clang++ clang++-14)
if(SQUALL_CLANGXX)
  add_test(NAME fuzz_libfuzzer
           COMMAND ${CMAKE_COMMAND} -DSOURCE=${PROJECT_SOURCE_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/fuzz_work
                   -DCLANGXX=${SQUALL_CLANGXX} -DGENERATOR=${CMAKE_GENERATOR} -DRUNS=1000000 -DSECONDS=1000
                   -DCGNS=${SQUALL_CGNS}
                   -P ${PROJECT_SOURCE_DIR}/tests/fuzz/run_fuzz.cmake)
  set_tests_properties(fuzz_libfuzzer PROPERTIES LABELS "slow;fuzz" TIMEOUT 5400)
endif()

add_test(NAME program_cli_exit_codes
         COMMAND ${CMAKE_COMMAND} -DSQUALL=$<TARGET_FILE:squall_program>
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli_exit_codes_work
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_exit_codes.cmake)
set_tests_properties(program_cli_exit_codes PROPERTIES LABELS "program")

# checkpoint, kill -9 and restart: the histories equal the uninterrupted run's
add_test(NAME program_restart_kill
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/restart_kill.sh $<TARGET_FILE:squall_program>
                 ${CMAKE_CURRENT_BINARY_DIR}/restart_kill_work)
set_tests_properties(program_restart_kill PROPERTIES LABELS "program" TIMEOUT 300)

# the progress line on a real pseudo-terminal (script), and never in a pipe or run.log
add_test(NAME program_progress_tty
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/progress_tty.sh $<TARGET_FILE:squall_program>
                 ${CMAKE_CURRENT_BINARY_DIR}/progress_tty_work)
set_tests_properties(program_progress_tty PROPERTIES LABELS "program" TIMEOUT 120)

# the M 0.9 SST cases and the subsonic SST grid: listed, checked, a bad regime, a short run
add_test(NAME program_sst_subsonic_cases
         COMMAND ${CMAKE_COMMAND} -DSQUALL=$<TARGET_FILE:squall_program>
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/sst_subsonic_cases_work
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/sst_subsonic_cases.cmake)
set_tests_properties(program_sst_subsonic_cases PROPERTIES LABELS "program" TIMEOUT 300)
