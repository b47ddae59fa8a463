// The image size a scene and its options give (render-internal).
#pragma once

#include "isect/render.hpp"

namespace isect::render::detail {

int image_width(const Scene& sc, const RenderOptions& opt);   // the option, else the scene's, else 256
int image_height(const Scene& sc, const RenderOptions& opt);  // likewise; from the width keeping the scene's aspect

}  // namespace isect::render::detail
