# isect_render: the distribution ray tracer (TBB for tiles; images through the isect_image module).
find_package(tomlplusplus CONFIG QUIET)
find_package(tinyobjloader CONFIG QUIET)
find_package(nlohmann_json CONFIG QUIET)
isect_module(isect_render ${CMAKE_CURRENT_SOURCE_DIR} isect::intersect isect_io isect_oracle TBB::tbb ${CMAKE_DL_LIBS})
# OpenImageIO lives in a module loaded on first image I/O (render/src/image.hpp says why): beside
# the programs in the build tree, in <libdir>/isect when installed.
include(GNUInstallDirs)
add_library(isect_image MODULE image/image_oiio.cpp)
target_include_directories(isect_image PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(isect_image PRIVATE PkgConfig::OIIO)
target_compile_options(isect_image PRIVATE -Wall -Wextra)
set_target_properties(isect_image PROPERTIES PREFIX "lib" LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin
                      CXX_VISIBILITY_PRESET hidden)
install(TARGETS isect_image LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/isect)
target_compile_definitions(isect_render PRIVATE ISECT_IMAGE_LIBDIR="${CMAKE_INSTALL_LIBDIR}")
add_dependencies(isect_render isect_image)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/extra.cmake)
  include(${CMAKE_CURRENT_SOURCE_DIR}/extra.cmake)
endif()
# OFF builds the tracer without the epsilon lab's artifact check (no --maps), only to measure what
# its counters cost a render with --maps off (scripts/check-overhead.sh).
option(ISECT_ARTIFACT_CHECK "Build the tracer's artifact check (--maps)" ON)
if(TARGET isect_render AND NOT ISECT_ARTIFACT_CHECK)
  target_compile_definitions(isect_render PRIVATE ISECT_ARTIFACT_CHECK=0)
endif()
