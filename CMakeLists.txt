cmake_minimum_required(VERSION 3.21)
project(isect VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Numerical-robustness and intersection test lab for ray tracing")

# Floating point is the subject: no contraction of a*b+c into an FMA behind our back,
# and never fast-math. Where an FMA is wanted the code calls std::fma and says so.
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  add_compile_options(-ffp-contract=off -fno-fast-math)
endif()
# GCC 12's SLP vectorizer (on at -O2 since GCC 12, with its very-cheap cost model, and at -O3) can
# drop the double->float rounding of a value stored in a float and widened again
# (tests/fp/narrowing.cpp has the repro): the pass is off for every build.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  add_compile_options(-fno-tree-slp-vectorize)
endif()
string(REGEX MATCH "fast-math|Ofast" _isect_fast "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_RELEASE}")
if(_isect_fast)
  message(FATAL_ERROR "isect must not be built with -ffast-math / -Ofast")
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

option(ISECT_BUILD_TOOLS  "Build the isect CLI, oracle, fuzz and render (needs CGAL, GMP, MPFR, OIIO)" ON)
option(ISECT_BUILD_TESTS  "Build the Catch2 tests" ON)
option(ISECT_BUILD_RENDER "Build the distribution ray tracer (needs OpenImageIO, TBB)" ON)
option(ISECT_BUILD_BENCH  "Build benchmarks (Google Benchmark, Embree)" ON)
option(ISECT_LIBFUZZER    "Also build libFuzzer targets when the compiler is clang" ON)
option(ISECT_AVX2         "Build the tracer and the benchmark for AVX2 + FMA (else the SIMD layer's portable backend)" ON)
set(ISECT_AVX2_FLAGS -mavx2 -mfma -ffp-contract=off)

# Every ctest entry runs one Catch2 test case by name (catch_discover_tests); a name that selects
# nothing (a ';' in a test name splits it into CMake list items) fails instead of passing.
# (Catch2 2.13 takes one --warn only.)
set(ISECT_CATCH_ARGS --warn NoTests)

find_package(glm CONFIG REQUIRED)
include(${PROJECT_SOURCE_DIR}/cmake/IsectModule.cmake)

add_subdirectory(intersect)

if(ISECT_BUILD_TOOLS)
  find_package(PkgConfig REQUIRED)
  find_package(CGAL CONFIG REQUIRED)
  pkg_check_modules(MPFR REQUIRED IMPORTED_TARGET mpfr)
  pkg_check_modules(GMP REQUIRED IMPORTED_TARGET gmp gmpxx)
  find_package(CLI11 CONFIG REQUIRED)
  find_package(fmt CONFIG REQUIRED)
  add_subdirectory(io)
  add_subdirectory(oracle)
  add_subdirectory(fuzz)
  if(ISECT_BUILD_RENDER)
    pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
    find_package(TBB CONFIG REQUIRED)
    add_subdirectory(render)
  endif()
  if(ISECT_BUILD_BENCH)
    add_subdirectory(bench)
  endif()
  add_subdirectory(cli)
endif()

if(ISECT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
