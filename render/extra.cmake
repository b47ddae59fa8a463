# Extra link dependencies of isect_render (included by render/CMakeLists.txt).
if(TARGET isect_render AND NOT TARGET tomlplusplus::tomlplusplus)
  message(FATAL_ERROR "isect_render needs toml++ (libtomlplusplus-dev)")
endif()
get_target_property(_isect_render_type isect_render TYPE)
if(NOT _isect_render_type STREQUAL "INTERFACE_LIBRARY")
  target_link_libraries(isect_render PUBLIC tomlplusplus::tomlplusplus tinyobjloader::tinyobjloader
                        nlohmann_json::nlohmann_json)
endif()
# The tracer's kernels (BVH node tests, batched leaves) run on the SIMD layer's AVX2 backend
# (isect/simd8.hpp); without ISECT_AVX2 on its portable one. No contraction still (-ffp-contract=off
# again after -mfma). Code that includes the tracer's internal headers (tests/render) is built with
# the same flags.
if(ISECT_AVX2 AND NOT _isect_render_type STREQUAL "INTERFACE_LIBRARY")
  target_compile_options(isect_render PRIVATE ${ISECT_AVX2_FLAGS})
endif()
