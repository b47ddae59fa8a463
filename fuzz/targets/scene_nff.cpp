// libFuzzer target: the NFF parser (render/src/nff.cpp). Input: the file's text.
#include <string>

#include "scene_check.hpp"

using namespace isect;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    fuzz_target::check_scene(render::parse_nff(text, "fuzz.nff"));
  } catch (const render::SceneError&) {
  }
  return 0;
}
