// libFuzzer target: the OBJ loader (render/src/scene_util.cpp: the checks, then tinyobjloader).
// Input: the file's text.
#include <string>

#include "../../render/src/scene_util.hpp"
#include "scene_check.hpp"

using namespace isect;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    std::vector<render::dvec3> normals;
    const auto tris = render::detail::load_obj_text(text, "fuzz.obj", &normals);
    if (tris.empty() || tris.size() % 3) fuzz_target::violated("triangles");
    for (const auto& v : tris) fuzz_target::require_vec(v, "vertex");
    if (!normals.empty() && normals.size() != tris.size()) fuzz_target::violated("normals");
  } catch (const render::SceneError&) {
  }
  return 0;
}
