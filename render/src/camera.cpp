// The pinhole / thin-lens camera: eye rays through image positions.
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <glm/geometric.hpp>

#include "isect/render.hpp"
#include "isect/simd8.hpp"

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
  column_sx.resize(std::size_t(std::max(W, 0)) + 3);
  for (int x = 0; x < int(column_sx.size()); ++x) {
    const double px = x + 0.5;
    column_sx[std::size_t(x)] = (2 * px / W - 1) * tan_half * aspect;  // ray()'s expression
  }
}

void CameraModel::centre_dirs_f32(int x0, int y, int n, float* dx, float* dy, float* dz) const {
  using namespace simd8;
  const double py = y + 0.5;
  const double sy = (1 - 2 * py / H) * tan_half;
  // dir = (fwd + sx right) + sy up, as ray() adds them; sy up is one product per component there too.
  const d4 fx = splatd4(fwd.x), fy = splatd4(fwd.y), fz = splatd4(fwd.z);
  const d4 rx = splatd4(right.x), ry = splatd4(right.y), rz = splatd4(right.z);
  const d4 ux = splatd4(sy * up.x), uy = splatd4(sy * up.y), uz = splatd4(sy * up.z);
  const double* col = column_sx.data() + x0;
  for (int k = 0; k < n; k += 4) {
    const d4 sx = load4(col + k);  // lanes past n: unused
    alignas(16) float lx[4], ly[4], lz[4];
    store(lx, to_float((fx + sx * rx) + ux));  // rounded to nearest, as float(double)
    store(ly, to_float((fy + sx * ry) + uy));
    store(lz, to_float((fz + sx * rz) + uz));
    for (int i = 0; i < 4 && k + i < n; ++i) dx[k + i] = lx[i], dy[k + i] = ly[i], dz[k + i] = lz[i];
  }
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
