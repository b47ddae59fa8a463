// SceneError: a refused scene, with the file, the line and the field.
#include "isect/render.hpp"

namespace isect::render {

SceneError::SceneError(std::string f, std::size_t l, std::string fld, const std::string& msg)
    : std::runtime_error(f + (l ? ":" + std::to_string(l) : std::string()) + ": " +
                         (fld.empty() ? std::string() : "'" + fld + "': ") + msg),
      file(std::move(f)), field(std::move(fld)), line(l) {}

}  // namespace isect::render
