# libFuzzer targets (fuzz/targets/<target>.cpp), each built two ways:
#  * always: fuzz_<target>_replay, the target with a small main that replays files; ctest runs it
#    over the seed corpus fuzz/corpus/<target>/ (tests fuzz/replay_<target>, in the asan build with
#    ASan + UBSan);
#  * with clang and ISECT_LIBFUZZER: fuzz_<target>, linked with -fsanitize=fuzzer plus ASan/UBSan.
#    When the main build uses g++, the target `libfuzzer` (not built by default) configures this
#    same source tree with clang++ into <build>/libfuzzer and builds the fuzzers there:
#    `cmake --build <build> --target libfuzzer`, binaries in <build>/libfuzzer/bin;
#  * for OSS-Fuzz / ClusterFuzzLite (fuzz/oss-fuzz/build.sh): ISECT_FUZZ_ENGINE holds the
#    engine's link flags ($LIB_FUZZING_ENGINE) and the instrumentation comes from CMAKE_CXX_FLAGS.
# Targets: the four primitives' routines (triangle, box, sphere, patch) and the parsers
# (casefile: the case-file reader; scene_toml, scene_nff, scene_obj: the scene loaders, when the
# renderer is built).
set(ISECT_FUZZ_ENGINE "" CACHE STRING
    "link flags of an external fuzzing engine (OSS-Fuzz's \$LIB_FUZZING_ENGINE); instrumentation from CMAKE_CXX_FLAGS")
set(_routines triangle box sphere patch)
set(_parsers casefile)
if(ISECT_BUILD_RENDER)  # isect_render is defined after this directory; linked by name
  list(APPEND _parsers scene_toml scene_nff scene_obj)
endif()
set(_corpus ${CMAKE_CURRENT_SOURCE_DIR}/../corpus)
enable_testing()

foreach(t ${_routines})
  add_executable(fuzz_${t}_replay ${t}.cpp replay_main.cpp)
  target_link_libraries(fuzz_${t}_replay PRIVATE isect::intersect isect_oracle)
  target_compile_options(fuzz_${t}_replay PRIVATE -Wall -Wextra)
  add_test(NAME fuzz/replay_${t} COMMAND fuzz_${t}_replay ${_corpus}/${t})
endforeach()
foreach(t ${_parsers})
  add_executable(fuzz_${t}_replay ${t}.cpp replay_main.cpp)
  target_link_libraries(fuzz_${t}_replay PRIVATE isect_io)
  if(t MATCHES "^scene_")
    target_link_libraries(fuzz_${t}_replay PRIVATE isect_render)
  endif()
  target_compile_options(fuzz_${t}_replay PRIVATE -Wall -Wextra)
  add_test(NAME fuzz/replay_${t} COMMAND fuzz_${t}_replay ${_corpus}/${t})
endforeach()

set(_instrument -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined -g)
set(_engine -fsanitize=fuzzer,address,undefined)
if(ISECT_FUZZ_ENGINE)
  set(_instrument "")
  separate_arguments(_engine UNIX_COMMAND "${ISECT_FUZZ_ENGINE}")
endif()
if(ISECT_FUZZ_ENGINE OR (ISECT_LIBFUZZER AND CMAKE_CXX_COMPILER_ID STREQUAL "Clang"))
  # The code under test is compiled into each fuzzer with coverage instrumentation (the registry's
  # sources; the parsers' sources); the oracle and the rest of the renderer stay uninstrumented.
  file(GLOB _registry ${PROJECT_SOURCE_DIR}/intersect/src/*.cpp)
  file(GLOB _io ${PROJECT_SOURCE_DIR}/io/src/*.cpp)
  set(_scene ${PROJECT_SOURCE_DIR}/render/src/scene_toml.cpp ${PROJECT_SOURCE_DIR}/render/src/nff.cpp
             ${PROJECT_SOURCE_DIR}/render/src/scene_util.cpp ${PROJECT_SOURCE_DIR}/render/src/builtin.cpp)
  set(_all)
  foreach(t ${_routines} ${_parsers})
    if(t IN_LIST _routines)
      add_executable(fuzz_${t} ${t}.cpp ${_registry})
      target_include_directories(fuzz_${t} PRIVATE ${PROJECT_SOURCE_DIR}/intersect/include)
      target_link_libraries(fuzz_${t} PRIVATE glm::glm isect_oracle)
    elseif(t STREQUAL "casefile")
      add_executable(fuzz_${t} ${t}.cpp ${_io})
      target_link_libraries(fuzz_${t} PRIVATE isect::intersect)
      target_include_directories(fuzz_${t} PRIVATE ${PROJECT_SOURCE_DIR}/io/include)
    else()
      # The parsers instrumented; the rest of isect_render (the SceneError type, the tracer the
      # built-in scenes sit beside) from the library.
      add_executable(fuzz_${t} ${t}.cpp ${_scene} ${_io})
      target_include_directories(fuzz_${t} PRIVATE ${PROJECT_SOURCE_DIR}/render/src)
      target_link_libraries(fuzz_${t} PRIVATE isect_render)
    endif()
    target_compile_options(fuzz_${t} PRIVATE ${_instrument})
    target_link_options(fuzz_${t} PRIVATE ${_engine})
    list(APPEND _all fuzz_${t})
  endforeach()
  add_custom_target(libfuzzer DEPENDS ${_all})
elseif(ISECT_LIBFUZZER AND NOT TARGET libfuzzer)
  find_program(ISECT_CLANGXX NAMES clang++ clang++-16 clang++-15 clang++-14)
  if(ISECT_CLANGXX)
    include(ExternalProject)
    set(_names)
    foreach(t ${_routines} ${_parsers})
      list(APPEND _names fuzz_${t})
    endforeach()
    ExternalProject_Add(libfuzzer
      SOURCE_DIR ${PROJECT_SOURCE_DIR}
      BINARY_DIR ${PROJECT_BINARY_DIR}/libfuzzer
      CMAKE_ARGS -DCMAKE_CXX_COMPILER=${ISECT_CLANGXX} -DCMAKE_BUILD_TYPE=RelWithDebInfo -G Ninja
                 -DISECT_BUILD_TESTS=OFF -DISECT_BUILD_RENDER=${ISECT_BUILD_RENDER}
                 -DISECT_BUILD_BENCH=OFF -DISECT_LIBFUZZER=ON
      BUILD_COMMAND ${CMAKE_COMMAND} --build <BINARY_DIR> --target ${_names}
      INSTALL_COMMAND ""
      BUILD_ALWAYS TRUE
      EXCLUDE_FROM_ALL TRUE)
    message(STATUS "libFuzzer targets: `cmake --build ${PROJECT_BINARY_DIR} --target libfuzzer` (clang: ${ISECT_CLANGXX})")
  else()
    message(STATUS "libFuzzer targets: no clang++ found; only the replay programs are built")
  endif()
endif()
