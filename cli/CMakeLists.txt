# The one CLI, `isect`, with its subcommands (each cmd_*.cpp registers itself).
file(GLOB _cli CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(NOT TARGET isect_bench)  # bench and table cost need the bench module (ISECT_BUILD_BENCH)
  list(FILTER _cli EXCLUDE REGEX "cmd_(bench|table_cost)\\.cpp$")
endif()
add_executable(isect ${_cli})
target_link_libraries(isect PRIVATE isect::intersect isect_io isect_oracle isect_fuzz CLI11::CLI11 fmt::fmt)
# CLI11 is header-only and most of the CLI's compile time: parsed once for all its files.
target_precompile_headers(isect PRIVATE <CLI/CLI.hpp>)
foreach(mod render bench)
  if(TARGET isect_${mod})
    string(TOUPPER ${mod} _M)
    target_link_libraries(isect PRIVATE isect_${mod})
    target_compile_definitions(isect PRIVATE ISECT_HAVE_${_M}=1)
  endif()
endforeach()
if(TARGET isect_render)  # main() joins the render's TBB workers before exit
  target_link_libraries(isect PRIVATE TBB::tbb)
endif()
target_compile_definitions(isect PRIVATE ISECT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# What the report says it was built with (the build type's flags and the project's own options).
string(TOUPPER "${CMAKE_BUILD_TYPE}" _isect_bt)
target_compile_definitions(isect PRIVATE
  ISECT_BUILD_FLAGS="${CMAKE_BUILD_TYPE}: ${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${_isect_bt}} -ffp-contract=off -fno-fast-math -fno-tree-slp-vectorize")
# isect report renders its Markdown to HTML with cmark-gfm (tables extension).
pkg_check_modules(CMARK_GFM REQUIRED IMPORTED_TARGET libcmark-gfm)
target_link_libraries(isect PRIVATE PkgConfig::CMARK_GFM)
target_compile_options(isect PRIVATE -Wall -Wextra)
install(TARGETS isect RUNTIME DESTINATION bin)
