# The consumer test: install isect into a fresh prefix, then configure, build (C++17) and run a tiny
# project that finds it with find_package(isect) and links isect::intersect.
set(_prefix ${CMAKE_CURRENT_BINARY_DIR}/prefix)
set(_build ${CMAKE_CURRENT_BINARY_DIR}/project-build)
add_test(NAME consumer/install
  COMMAND ${CMAKE_COMMAND} --install ${PROJECT_BINARY_DIR} --prefix ${_prefix})
add_test(NAME consumer/configure
  COMMAND ${CMAKE_COMMAND} -S ${CMAKE_CURRENT_SOURCE_DIR}/project -B ${_build} -G Ninja
          -DCMAKE_PREFIX_PATH=${_prefix} -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER}
          # the same sanitizer flags as the library it links (asan preset); empty otherwise
          "-DCMAKE_CXX_FLAGS=${CMAKE_CXX_FLAGS}" "-DCMAKE_EXE_LINKER_FLAGS=${CMAKE_EXE_LINKER_FLAGS}")
add_test(NAME consumer/build COMMAND ${CMAKE_COMMAND} --build ${_build})
add_test(NAME consumer/run COMMAND ${_build}/consumer)
add_test(NAME consumer/readme_example COMMAND ${_build}/example)
add_test(NAME consumer/pkgconfig
  COMMAND sh -c "PKG_CONFIG_PATH=${_prefix}/lib/pkgconfig pkg-config --cflags --libs isect | grep -q -- -lisect_intersect")
set_tests_properties(consumer/install PROPERTIES FIXTURES_SETUP isect_prefix)
set_tests_properties(consumer/configure PROPERTIES FIXTURES_REQUIRED isect_prefix FIXTURES_SETUP isect_consumer_cfg)
set_tests_properties(consumer/build PROPERTIES FIXTURES_REQUIRED isect_consumer_cfg FIXTURES_SETUP isect_consumer_bin)
set_tests_properties(consumer/run PROPERTIES FIXTURES_REQUIRED isect_consumer_bin PASS_REGULAR_EXPRESSION "consumer ok")
set_tests_properties(consumer/readme_example PROPERTIES FIXTURES_REQUIRED isect_consumer_bin PASS_REGULAR_EXPRESSION "leaves the triangle")
set_tests_properties(consumer/pkgconfig PROPERTIES FIXTURES_REQUIRED isect_prefix)
