# isect_oracle: exact answers. CGAL, GMP, MPFR and MPFI stay private to oracle/src.
isect_module(isect_oracle ${CMAKE_CURRENT_SOURCE_DIR} isect::intersect)
if(TARGET isect_oracle AND NOT CMAKE_VERSION VERSION_LESS 3.0)
  get_target_property(_type isect_oracle TYPE)
  if(NOT _type STREQUAL "INTERFACE_LIBRARY")
    # MPFI (interval arithmetic on MPFR, Debian's libmpfi-dev) has no pkg-config file.
    find_library(ISECT_MPFI_LIBRARY mpfi REQUIRED)
    target_link_libraries(isect_oracle PRIVATE CGAL::CGAL ${ISECT_MPFI_LIBRARY} PkgConfig::MPFR PkgConfig::GMP)
  endif()
endif()
if(ISECT_AVX2 AND TARGET isect_oracle)
  set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/src/triangle.cpp PROPERTIES COMPILE_OPTIONS "${ISECT_AVX2_FLAGS}")
endif()
