# The squall program. Its target is squall_program (the library already owns the name
# `squall`); the executable is called squall.
find_package(tomlplusplus REQUIRED)

# The program's headers, for the program and its tests (tests/program).
add_library(squall_program_headers INTERFACE)
target_include_directories(squall_program_headers INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(squall_program_headers INTERFACE squall::squall tomlplusplus::tomlplusplus squall_cgns)
target_compile_definitions(squall_program_headers INTERFACE SQUALL_VERSION="${PROJECT_VERSION}")
# GCC 12 reports -Wrestrict false positives inside std::string's operator+ at -O3 (GCC
# bug 105329, fixed in GCC 13), which would fail -Werror builds of the message code.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(squall_program_headers INTERFACE -Wno-restrict)
endif()

# The command layer (cli.hpp and every run path) compiled once, here: the program and the
# tests that drive the command line link it (run_squall.hpp) instead of instantiating the
# solvers for double and complex in each of their translation units.
add_library(squall_commands STATIC run_squall.cpp)
target_link_libraries(squall_commands PUBLIC squall_program_headers squall_threads PRIVATE squall_flags)

add_executable(squall_program main.cpp)
set_target_properties(squall_program PROPERTIES OUTPUT_NAME squall)
target_link_libraries(squall_program PRIVATE squall_commands squall_flags squall_mpi)
