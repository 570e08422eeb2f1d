squall_test(test_scalar test_scalar.cpp)
squall_test(test_parallel test_parallel.cpp)
squall_test(test_simd_access test_simd_access.cpp)
