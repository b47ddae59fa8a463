find_package(Catch2 2 CONFIG REQUIRED)
include(Catch)

# Catch2's main is the costliest translation unit of the tests: compiled once, linked into every
# test program. Each test target precompiles <catch2/catch.hpp> for its own files.
add_library(isect_test_main OBJECT main.cpp)
target_link_libraries(isect_test_main PUBLIC Catch2::Catch2)
function(isect_test_target name)
  target_link_libraries(${name} PRIVATE isect_test_main Catch2::Catch2)
  target_precompile_headers(${name} PRIVATE <catch2/catch.hpp>)
endfunction()

# Unit tests of the intersect library: one file per header (tests/intersect/<header>.cpp).
file(GLOB ISECT_INTERSECT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/intersect/*.cpp)
add_executable(test_intersect ${ISECT_INTERSECT_TESTS})
isect_test_target(test_intersect)
target_link_libraries(test_intersect PRIVATE isect::intersect)
target_include_directories(test_intersect PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(test_intersect PRIVATE ISECT_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
catch_discover_tests(test_intersect TEST_PREFIX "intersect/" EXTRA_ARGS ${ISECT_CATCH_ARGS})

if(ISECT_BUILD_TOOLS)
  foreach(mod io oracle fuzz render bench cli hostile regressions)
    file(GLOB _srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${mod}/*.cpp)
    if(_srcs AND (NOT mod STREQUAL "render" OR TARGET isect_render) AND (NOT mod STREQUAL "bench" OR TARGET isect_bench))
      add_executable(test_${mod} ${_srcs})
      isect_test_target(test_${mod})
      target_link_libraries(test_${mod} PRIVATE isect::intersect)
      target_include_directories(test_${mod} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
      target_compile_definitions(test_${mod} PRIVATE ISECT_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
                                 ISECT_BIN_DIR="${PROJECT_BINARY_DIR}/bin")
      set(_deps isect_io)
      if(TARGET isect_oracle)
        list(APPEND _deps isect_oracle)
      endif()
      if(TARGET isect_fuzz)
        list(APPEND _deps isect_fuzz)
      endif()
      if(mod STREQUAL "bench")
        list(APPEND _deps isect_bench)
      endif()
      if(mod STREQUAL "render")
        list(APPEND _deps isect_render)
        if(ISECT_AVX2)  # the tracer's internal headers with the tracer's own flags (render/extra.cmake)
          target_compile_options(test_${mod} PRIVATE ${ISECT_AVX2_FLAGS})
        endif()
      endif()
      target_link_libraries(test_${mod} PRIVATE ${_deps})
      if(TARGET isect_bench)  # `isect bench` and `isect table cost` exist
        target_compile_definitions(test_${mod} PRIVATE ISECT_HAVE_BENCH=1)
      endif()
      catch_discover_tests(test_${mod} TEST_PREFIX "${mod}/" EXTRA_ARGS ${ISECT_CATCH_ARGS})
    endif()
  endforeach()
endif()

# isect report end to end, with the browser test (headless Chromium): not in sanitizer builds,
# where the report's dozen child runs would take minutes.
if(TARGET isect AND NOT CMAKE_CXX_FLAGS MATCHES "sanitize")
  add_executable(test_report report/report.cpp)
  isect_test_target(test_report)
  target_include_directories(test_report PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(test_report PRIVATE ISECT_BIN_DIR="${PROJECT_BINARY_DIR}/bin")
  add_dependencies(test_report isect)
  catch_discover_tests(test_report TEST_PREFIX "report/" EXTRA_ARGS ${ISECT_CATCH_ARGS})
endif()

add_subdirectory(consumer)

# The floating-point build test: -ffp-contract=off must hold even where FMA instructions exist.
add_executable(test_fp fp/contract_test.cpp fp/contract_off.cpp fp/contract_fast.cpp fp/narrowing.cpp)
target_link_libraries(test_fp PRIVATE isect_test_main Catch2::Catch2)
# -O2 in both: GCC fuses a*b+c only from -O2 on, so the control must be built where it would.
set_source_files_properties(fp/contract_off.cpp PROPERTIES COMPILE_OPTIONS "-O2;-mfma")
set_source_files_properties(fp/contract_fast.cpp PROPERTIES COMPILE_OPTIONS "-O2;-mfma;-ffp-contract=fast")
catch_discover_tests(test_fp TEST_PREFIX "fp/" EXTRA_ARGS ${ISECT_CATCH_ARGS})

# The shard recipes (scripts/fuzz-shards.sh with GNU parallel, scripts/fuzz-shards.slurm as a job
# array would run it): merged summaries equal the unsharded campaign's.
if(TARGET isect)
  add_test(NAME shards/parallel_and_job_array
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/shards/shards_test.sh $<TARGET_FILE:isect> ${PROJECT_SOURCE_DIR})
endif()

# The ClusterFuzzLite/OSS-Fuzz build script, run locally for one target (tests/fuzz_build). It builds
# with its own flags whatever this build's are: once, in the non-sanitizer build.
if(NOT CMAKE_CXX_FLAGS MATCHES "sanitize")
  add_test(NAME fuzz/oss_fuzz_build_sh COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_build/oss_fuzz_build_test.sh ${PROJECT_SOURCE_DIR})
endif()
