// libFuzzer target: the TOML scene loader (render/src/scene_toml.cpp). Input: the file's text. Its
// directory does not exist, so relative OBJ and image paths fail to open.
#include <string>

#include "scene_check.hpp"

using namespace isect;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    fuzz_target::check_scene(render::parse_scene_toml(text, "/nonexistent-isect-fuzz/scene.toml"));
  } catch (const render::SceneError&) {
  }
  return 0;
}
