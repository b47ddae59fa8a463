# isect_render: the distribution ray tracer (OpenImageIO for images, TBB for tiles).
find_package(tomlplusplus CONFIG QUIET)
find_package(tinyobjloader CONFIG QUIET)
find_package(nlohmann_json CONFIG QUIET)
isect_module(isect_render ${CMAKE_CURRENT_SOURCE_DIR} isect::intersect isect_io isect_oracle PkgConfig::OIIO TBB::tbb)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/extra.cmake)
  include(${CMAKE_CURRENT_SOURCE_DIR}/extra.cmake)
endif()
# OFF builds the tracer without the epsilon lab's artifact check (no --maps), only to measure what
# its counters cost a render with --maps off (scripts/check-overhead.sh).
option(ISECT_ARTIFACT_CHECK "Build the tracer's artifact check (--maps)" ON)
if(TARGET isect_render AND NOT ISECT_ARTIFACT_CHECK)
  target_compile_definitions(isect_render PRIVATE ISECT_ARTIFACT_CHECK=0)
endif()
