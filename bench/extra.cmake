# bench/extra.cmake — what the benchmark module needs beyond isect_module():
# AVX2 for the batched kernels, the peers (Embree 3, CGAL in one TU), and the AVX2 twin of the
# batch8 tests.

# The timing harness and the kernels it times are compiled for the machine's vector unit. No
# contraction still (the top-level -ffp-contract=off comes first; repeat it after -mfma).
target_compile_options(isect_bench PRIVATE -mavx2 -mfma -ffp-contract=off)

find_package(embree 3 CONFIG QUIET)
if(TARGET embree)
  target_link_libraries(isect_bench PRIVATE embree)
  target_compile_definitions(isect_bench PRIVATE ISECT_HAVE_EMBREE=1)
endif()
find_package(Threads REQUIRED)
target_link_libraries(isect_bench PRIVATE CGAL::CGAL PkgConfig::GMP PkgConfig::MPFR Threads::Threads)
if(TARGET isect_fuzz)
  target_link_libraries(isect_bench PUBLIC isect_fuzz)
endif()
if(TARGET isect_render)
  target_link_libraries(isect_bench PUBLIC isect_render)
  target_compile_definitions(isect_bench PRIVATE ISECT_HAVE_RENDER=1)
endif()
target_compile_definitions(isect_bench PRIVATE ISECT_BENCH_CXX_FLAGS="${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_RELEASE}"
                           ISECT_BENCH_BUILD_TYPE="${CMAKE_BUILD_TYPE}")

# The batch8 and BVH node-kernel tests once more, compiled for AVX2 (test_intersect itself is
# built without -mavx2 and tests the portable backend). Registered with ctest as intersect/avx2/...
if(ISECT_BUILD_TESTS)
  find_package(Catch2 2 CONFIG REQUIRED)
  include(Catch)
  enable_testing()
  file(GLOB _b8 CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/intersect/batch8*.cpp ${PROJECT_SOURCE_DIR}/tests/intersect/bvh*.cpp)
  if(_b8)
    add_executable(test_batch8_avx2 ${_b8})
    # isect_test_main (tests/CMakeLists.txt): Catch2's main, compiled once for all test programs.
    target_link_libraries(test_batch8_avx2 PRIVATE isect::intersect isect_test_main Catch2::Catch2)
    target_include_directories(test_batch8_avx2 PRIVATE ${PROJECT_SOURCE_DIR}/tests)
    target_compile_definitions(test_batch8_avx2 PRIVATE ISECT_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data")
    target_compile_options(test_batch8_avx2 PRIVATE -mavx2 -mfma -ffp-contract=off)
    catch_discover_tests(test_batch8_avx2 TEST_PREFIX "intersect/avx2/" EXTRA_ARGS ${ISECT_CATCH_ARGS})
  endif()
endif()
