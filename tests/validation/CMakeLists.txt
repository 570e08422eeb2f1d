# Validation cases of shared/validation.md against published numerical references and
# experiment. The long runs are labelled slow (CI does not run them by default:
# `ctest -L slow` does); test_validation_smoke is the quick check of the same code paths.
foreach(t test_naca0012_euler test_oneram6_euler test_naca0012_turbulent)
  squall_test(${t} ${t}.cpp LABELS slow TIMEOUT 5400)
  target_compile_definitions(${t} PRIVATE SQUALL_REFERENCE_DIR="${SQUALL_REFERENCE_DIR}")
endforeach()

squall_test(test_validation_smoke test_validation_smoke.cpp)
target_compile_definitions(test_validation_smoke PRIVATE SQUALL_REFERENCE_DIR="${SQUALL_REFERENCE_DIR}")

squall_test(test_low_mach_euler test_low_mach_euler.cpp)
