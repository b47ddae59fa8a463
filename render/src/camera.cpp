// The pinhole / thin-lens camera: eye rays through image positions.
#include <cmath>
#include <stdexcept>

#include <glm/geometric.hpp>

#include "isect/render.hpp"

namespace isect::render {

CameraProblem camera_problem(const Camera& c) {
  const dvec3 f = c.at - c.from;
  const double flen = glm::length(f);
  if (!(flen > 0) || !std::isfinite(flen)) return CameraProblem::coincide;
  if (!(glm::length(glm::cross(f / flen, c.up)) > 0)) return CameraProblem::up_parallel;
  return CameraProblem::none;
}

CameraModel::CameraModel(const Camera& c, int width, int height) : cam(c), W(width), H(height) {
  switch (camera_problem(c)) {
    case CameraProblem::coincide: throw std::invalid_argument("camera: 'from' and 'at' coincide (or are too far apart)");
    case CameraProblem::up_parallel: throw std::invalid_argument("camera: 'up' is parallel to the view direction");
    case CameraProblem::none: break;
  }
  const dvec3 f = c.at - c.from;
  const double flen = glm::length(f);
  fwd = f / flen;
  // The image's right is view x up. This is also the SPD's convention: its preview
  // (lib_create_view_matrix) maps right = up x view to screen x with a negative scale, and its
  // POV-Ray output writes `right -(up x view)`, so SPD images are not mirrored under it.
  right = glm::normalize(glm::cross(fwd, c.up));
  up = glm::cross(right, fwd);
  tan_half = std::tan(c.fov_deg * 3.14159265358979323846 / 360.0);
  // NFF's angle reaches the centres of the outer pixel rows, half a pixel inside the image edge.
  if (c.angle_at_pixel_centres && height > 1) tan_half *= double(height) / double(height - 1);
  aspect = double(W) / double(H);
  focus = c.focus_distance > 0 ? c.focus_distance : flen;
  lens = c.thin_lens && c.aperture > 0;
}

void CameraModel::ray(double px, double py, double lx, double ly, dvec3& o, dvec3& d) const {
  const double sx = (2 * px / W - 1) * tan_half * aspect;
  const double sy = (1 - 2 * py / H) * tan_half;
  const dvec3 dir = fwd + sx * right + sy * up;
  o = cam.from;
  d = dir;
  if (lens) {
    // dir has a unit component along fwd, so focus * dir lies on the focal plane: every lens
    // point of one image position aims at that same point.
    const dvec3 focal = cam.from + focus * dir;
    o = cam.from + cam.aperture * (lx * right + ly * up);
    d = focal - o;
  }
}

}  // namespace isect::render
