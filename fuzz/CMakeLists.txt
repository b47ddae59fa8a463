# isect_fuzz: generators (families), the campaign runner, and the libFuzzer targets.
isect_module(isect_fuzz ${CMAKE_CURRENT_SOURCE_DIR} isect::intersect isect_io isect_oracle)
find_package(nlohmann_json CONFIG REQUIRED)
find_package(Threads REQUIRED)
target_link_libraries(isect_fuzz PRIVATE nlohmann_json::nlohmann_json PUBLIC Threads::Threads)
target_compile_definitions(isect_fuzz PRIVATE ISECT_VERSION="${PROJECT_VERSION}")
# The group packs run the library's one-ray batch kernels: on the AVX2 backend as the tracer does.
if(ISECT_AVX2)
  set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/src/lane_twins.cpp PROPERTIES COMPILE_OPTIONS "${ISECT_AVX2_FLAGS}")
endif()
# The replay tests live in targets/; ctest only descends into directories with testing enabled.
enable_testing()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/targets/CMakeLists.txt)
  add_subdirectory(targets)
endif()
