# isect_render: the distribution ray tracer (OpenImageIO for images, TBB for tiles).
find_package(tomlplusplus CONFIG QUIET)
find_package(tinyobjloader CONFIG QUIET)
find_package(nlohmann_json CONFIG QUIET)
isect_module(isect_render ${CMAKE_CURRENT_SOURCE_DIR} isect::intersect isect_io isect_oracle PkgConfig::OIIO TBB::tbb)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/extra.cmake)
  include(${CMAKE_CURRENT_SOURCE_DIR}/extra.cmake)
endif()
