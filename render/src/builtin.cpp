// Built-in scenes (builtin:NAME[:SIZE]).
#include <algorithm>
#include <cmath>
#include <functional>

#include <glm/geometric.hpp>

#include "isect/render.hpp"
#include "scene_util.hpp"

namespace isect::render {
namespace {

using detail::add_material;
constexpr double kPi = 3.14159265358979323846;

// Rotation of v about the unit axis a by angle t (right-handed; SPD's lib_create_axis_rotate_matrix
// applied to a row vector is the same rotation).
dvec3 rotate(const dvec3& v, const dvec3& a, double t) {
  const double c = std::cos(t), s = std::sin(t);
  return v * c + glm::cross(a, v) * s + a * glm::dot(a, v) * (1 - c);
}

Object sphere(const dvec3& c, double r, int mat) {
  Object o;
  o.kind = ShapeKind::sphere;
  o.center = c;
  o.radius = r;
  o.material = mat;
  return o;
}

Object quad(const dvec3& a, const dvec3& b, const dvec3& c, const dvec3& d, int mat) {  // a b c d in order
  Object o;
  o.kind = ShapeKind::mesh;
  o.material = mat;
  o.triangles = {a, b, c, a, c, d};
  return o;
}

// SPD balls (sphereflake): Haines' balls.c, size factor SF -> sum_{i<=SF} 9^i spheres, the beige
// floor square, three lights, view from (2.1, 1.3, 1.7) at the origin, fov 45, 512x512.
Scene balls(int sf) {
  Scene s;
  s.name = "balls:" + std::to_string(sf);
  s.spd = true;
  s.width = s.height = 512;
  s.background = {0.078, 0.361, 0.753};
  s.camera.from = {2.1, 1.3, 1.7};
  s.camera.at = {0, 0, 0};
  s.camera.up = {0, 0, 1};
  s.camera.fov_deg = 45;
  s.camera.angle_at_pixel_centres = true;
  const double k = std::sqrt(3.0) / 6.0;  // SPD: sqrt(#lights) / (2 #lights)
  s.ambient = dvec3(k);
  for (dvec3 p : {dvec3(4, 3, 2), dvec3(1, -4, 4), dvec3(-3, 1, 5)}) {
    Light l;
    l.position = p;
    l.color = dvec3(k);
    s.lights.push_back(l);
  }
  Material floor;
  floor.name = "floor"; floor.kind = MaterialKind::nff; floor.color = {1.0, 0.75, 0.33}; floor.kd = 0.8;
  const int fm = add_material(s, floor);
  Material ball;
  // lib_output_color(.., kd 0.5, ks 0.5, shine 0.5, shine angle 37): NFF exponent log(0.5)/log(cos 37deg).
  ball.name = "ball"; ball.kind = MaterialKind::nff; ball.color = {1.0, 0.9, 0.7}; ball.kd = 0.5; ball.ks = 0.5;
  ball.exponent = std::log(0.5) / std::log(std::cos(37.0 * kPi / 180.0));
  const int bm = add_material(s, ball);
  const double R = 1.0;
  s.objects.push_back(quad({12 * R, 12 * R, -R / 2}, {-12 * R, 12 * R, -R / 2}, {-12 * R, -12 * R, -R / 2},
                           {12 * R, -12 * R, -R / 2}, fm));
  // The nine child directions (create_objset).
  dvec3 objset[9];
  {
    const double d = 1.0 / std::sqrt(2.0);
    dvec3 trio[3] = {{d, d, 0}, {d, 0, -d}, {0, d, -d}};
    const dvec3 axis = glm::normalize(dvec3(1, -1, 0));
    const double ang = std::asin(2.0 / std::sqrt(6.0));
    for (dvec3& t : trio) t = rotate(t, axis, ang);
    for (int set = 0; set < 3; ++set)
      for (int v = 0; v < 3; ++v) objset[set * 3 + v] = rotate(trio[v], {0, 0, 1}, set * 2.0 * kPi / 3.0);
  }
  std::function<void(int, dvec3, double, dvec3, double)> out = [&](int depth, dvec3 c, double r, dvec3 dir,
                                                                  double ratio) {
    s.objects.push_back(sphere(c, r, bm));
    if (depth <= 0) return;
    --depth;
    dvec3 axis(0.0);
    double angle = 0;
    bool flip = false, ident = false;
    const dvec3 cr = glm::cross(dvec3(0, 0, 1), dir);
    if (glm::length(cr) < 1e-12) {
      // Along +-z up to rounding: balls.c's identity / half-turn cases (a zero cross product
      // cannot be normalised).
      (dir.z > 0 ? ident : flip) = true;
    } else {
      axis = glm::normalize(cr);
      angle = std::acos(std::clamp(dir.z / glm::length(dir), -1.0, 1.0));
    }
    const double scale = r * (1.0 + ratio);
    for (int v = 0; v < 9; ++v) {
      dvec3 p = objset[v];
      if (flip) p = rotate(p, {0, 1, 0}, kPi);
      else if (!ident) p = rotate(p, axis, angle);
      const dvec3 child = p * scale + c;
      const double cr = r * ratio;
      const dvec3 cd = (child - c) / scale;
      out(depth, child, cr, cd, ratio);
    }
  };
  out(sf, {0, 0, 0}, R / 2.0, {0, 0, 1}, 1.0 / 3.0);
  return s;
}

// A mount-style scene: a diamond-square fractal terrain as a true height field (bilinear cells
// traversed by the DDA) with four glass spheres, one light.
Scene mount(int sf) {
  Scene s;
  s.name = "mount:" + std::to_string(sf);
  s.width = s.height = 512;
  s.background = {0.078, 0.361, 0.753};
  s.camera.from = {-1.6, -3.2, 1.6};
  s.camera.at = {0, 0, 0.15};
  s.camera.up = {0, 0, 1};
  s.camera.fov_deg = 45;
  s.ambient = dvec3(0.25);
  Light l;
  l.position = {-4, -8, 8};
  l.color = dvec3(0.75);
  s.lights.push_back(l);
  Material rock;
  rock.name = "terrain"; rock.kind = MaterialKind::diffuse; rock.color = {0.75, 0.65, 0.5};
  const int rm = add_material(s, rock);
  Material glass;
  glass.name = "glass"; glass.kind = MaterialKind::dielectric; glass.ior = 1.5;
  const int gm = add_material(s, glass);
  Object t;
  t.name = "terrain";
  t.kind = ShapeKind::heightfield;
  t.material = rm;
  t.hf = detail::fractal_heightfield(std::max(1, sf), -2, -2, 4, 0.6, 0.55, 7);
  // Heights where the spheres sit, so they rest on the terrain.
  auto height_at = [&](double x, double y) {
    const auto& hf = t.hf;
    int i = std::clamp(int((x - hf.x0) / hf.sx), 0, hf.nx - 1), j = std::clamp(int((y - hf.y0) / hf.sy), 0, hf.ny - 1);
    return hf.h[std::size_t(j) * (hf.nx + 1) + i];
  };
  s.objects.push_back(t);
  const dvec3 cs[4] = {{-0.6, -0.5, 0}, {0.5, -0.7, 0}, {0.2, 0.4, 0}, {-0.3, 0.6, 0}};
  const double rs[4] = {0.35, 0.25, 0.3, 0.2};
  for (int i = 0; i < 4; ++i) {
    dvec3 c = cs[i];
    c.z = height_at(c.x, c.y) + rs[i] * 0.8 + 0.3;
    s.objects.push_back(sphere(c, rs[i], gm));
  }
  return s;
}

// Cornell-style box: diffuse walls (red left, green right), a glossy (Phong) sphere, a glass
// sphere, a rectangular area light just below the ceiling.
Scene cornell() {
  Scene s;
  s.name = "cornell";
  s.width = s.height = 256;
  s.camera.from = {0.5, -1.35, 0.5};
  s.camera.at = {0.5, 0.5, 0.5};
  s.camera.up = {0, 0, 1};
  s.camera.fov_deg = 40;
  s.ambient = dvec3(0.05);
  Material white; white.name = "white"; white.color = dvec3(0.75);
  Material red; red.name = "red"; red.color = {0.75, 0.15, 0.12};
  Material green; green.name = "green"; green.color = {0.15, 0.6, 0.15};
  Material gloss; gloss.name = "glossy"; gloss.kind = MaterialKind::phong; gloss.color = {0.3, 0.3, 0.7};
  gloss.kd = 0.4; gloss.ks = 0.6; gloss.exponent = 80;
  Material glass; glass.name = "glass"; glass.kind = MaterialKind::dielectric; glass.ior = 1.5;
  const int w = add_material(s, white), r = add_material(s, red), g = add_material(s, green),
            gl = add_material(s, gloss), gs = add_material(s, glass);
  s.objects.push_back(quad({0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, w));   // floor
  s.objects.push_back(quad({0, 0, 1}, {0, 1, 1}, {1, 1, 1}, {1, 0, 1}, w));   // ceiling
  s.objects.push_back(quad({0, 1, 0}, {1, 1, 0}, {1, 1, 1}, {0, 1, 1}, w));   // back
  s.objects.push_back(quad({0, 0, 0}, {0, 1, 0}, {0, 1, 1}, {0, 0, 1}, r));   // left
  s.objects.push_back(quad({1, 0, 0}, {1, 0, 1}, {1, 1, 1}, {1, 1, 0}, g));   // right
  s.objects.push_back(sphere({0.3, 0.6, 0.2}, 0.2, gl));
  s.objects.push_back(sphere({0.72, 0.35, 0.18}, 0.18, gs));
  Light l;
  l.kind = LightKind::rect;
  l.position = {0.35, 0.35, 0.995};
  l.edge1 = {0.3, 0, 0};
  l.edge2 = {0, 0.3, 0};
  l.color = dvec3(1.0);
  s.lights.push_back(l);
  return s;
}

// Depth of field: a row of spheres receding from a thin-lens camera focused on the middle one.
Scene dof() {
  Scene s;
  s.name = "dof";
  s.width = 320; s.height = 200;
  s.background = {0.6, 0.7, 0.9};
  s.camera.thin_lens = true;
  s.camera.from = {0, -6, 1};
  s.camera.at = {0, 0, 0.4};
  s.camera.up = {0, 0, 1};
  s.camera.fov_deg = 35;
  s.camera.aperture = 0.15;
  s.ambient = dvec3(0.1);
  Material fl; fl.name = "floor"; fl.color = dvec3(0.6);
  Material b; b.name = "ball"; b.color = {0.8, 0.3, 0.2};
  const int fm = add_material(s, fl), bm = add_material(s, b);
  s.objects.push_back(quad({-20, -20, 0}, {20, -20, 0}, {20, 20, 0}, {-20, 20, 0}, fm));
  for (int i = 0; i < 7; ++i) s.objects.push_back(sphere({-1.8 + 0.9 * i, -3.0 + 1.5 * i, 0.4}, 0.4, bm));
  // Focus on the middle sphere (index 3): its distance along the view direction.
  const dvec3 fwd = glm::normalize(s.camera.at - s.camera.from);
  s.camera.focus_distance = glm::dot(dvec3(-1.8 + 2.7, 1.5, 0.4) - s.camera.from, fwd);
  Light l; l.position = {4, -6, 8}; l.color = dvec3(0.9);
  s.lights.push_back(l);
  return s;
}

// Motion blur: a sphere moving across the view during the shutter [0, 1], a static one beside it.
Scene motion() {
  Scene s;
  s.name = "motion";
  s.width = 256; s.height = 192;
  s.background = {0.6, 0.7, 0.9};
  s.camera.from = {0, -5, 1.5};
  s.camera.at = {0, 0, 0.5};
  s.camera.up = {0, 0, 1};
  s.camera.fov_deg = 40;
  s.shutter_open = 0; s.shutter_close = 1;
  s.ambient = dvec3(0.1);
  Material fl; fl.name = "floor"; fl.color = dvec3(0.6);
  Material b; b.name = "ball"; b.color = {0.2, 0.4, 0.8};
  const int fm = add_material(s, fl), bm = add_material(s, b);
  s.objects.push_back(quad({-20, -20, 0}, {20, -20, 0}, {20, 20, 0}, {-20, 20, 0}, fm));
  Object mv = sphere({-1.2, 0, 0.5}, 0.5, bm);
  mv.name = "moving";
  mv.velocity = {1.2, 0, 0};
  s.objects.push_back(mv);
  s.objects.push_back(sphere({1.5, 1, 0.5}, 0.5, bm));
  Light l; l.position = {3, -4, 6}; l.color = dvec3(0.9);
  s.lights.push_back(l);
  return s;
}

// The seed's soft-shadow scene: a sphere over a plane under a rectangular area light.
Scene softshadow() {
  Scene s;
  s.name = "softshadow";
  s.width = s.height = 256;
  s.camera.from = {0, -4, 3};
  s.camera.at = {0, 0, 0.3};
  s.camera.up = {0, 0, 1};
  s.camera.fov_deg = 40;
  s.ambient = dvec3(0.05);
  Material fl; fl.name = "plane"; fl.color = dvec3(0.8);
  Material b; b.name = "object"; b.color = {0.8, 0.5, 0.2};
  const int fm = add_material(s, fl), bm = add_material(s, b);
  s.objects.push_back(quad({-5, -5, 0}, {5, -5, 0}, {5, 5, 0}, {-5, 5, 0}, fm));
  s.objects.push_back(sphere({0, 0, 0.8}, 0.5, bm));
  Light l;
  l.kind = LightKind::rect;
  l.position = {-0.75, -0.75, 3};
  l.edge1 = {1.5, 0, 0};
  l.edge2 = {0, 1.5, 0};
  l.color = dvec3(1.0);
  s.lights.push_back(l);
  return s;
}


// ---------------------------------------------------------------- the epsilon lab's scenes
// Each is there to provoke one failure of a ray-offset strategy; all are small (fast to render
// with --maps) and of unit scale, to be scaled and moved with --scene-scale / --scene-offset.

// A closed box mesh (12 triangles, outward winding) from lo to hi.
Object box_mesh(const dvec3& lo, const dvec3& hi, int mat, const std::string& name) {
  Object o;
  o.kind = ShapeKind::mesh;
  o.material = mat;
  o.name = name;
  const dvec3 p[8] = {{lo.x, lo.y, lo.z}, {hi.x, lo.y, lo.z}, {hi.x, hi.y, lo.z}, {lo.x, hi.y, lo.z},
                      {lo.x, lo.y, hi.z}, {hi.x, lo.y, hi.z}, {hi.x, hi.y, hi.z}, {lo.x, hi.y, hi.z}};
  const int f[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {2, 3, 7, 6}, {1, 2, 6, 5}, {0, 4, 7, 3}};
  for (const auto& q : f) {
    for (int k : {q[0], q[1], q[2], q[0], q[2], q[3]}) o.triangles.push_back(p[k]);
  }
  return o;
}

// Leaks (offsets too large): a 2 mm opaque wall and a 2 mm glass pane (both closed slabs, 12
// triangles each) standing on a floor, the light low behind them, the camera near their feet.
// The floor at the wall's foot is in its shadow: a shadow ray from there passes through the wall
// within a few mm of its origin, so an eps-ray tmin or an eps-normal step larger than that jumps
// past the wall and lights a strip at its foot. A ray refracted into the pane meets its far side
// 2 mm on: a larger tmin skips it, and the ray travels on "inside" the glass.
Scene thin() {
  Scene s;
  s.name = "thin";
  s.width = 200; s.height = 150;
  s.camera.from = {0.0, -0.62, 0.62};
  s.camera.at = {0.0, 0.0, 0.02};
  s.camera.up = {0, 0, 1};
  s.camera.fov_deg = 40;
  s.ambient = dvec3(0.05);
  s.background = {0.05, 0.05, 0.08};
  Material fl; fl.name = "floor"; fl.color = dvec3(0.75);
  Material w; w.name = "wall"; w.color = {0.8, 0.35, 0.3};
  Material g; g.name = "glass"; g.kind = MaterialKind::dielectric; g.ior = 1.5;
  const int fm = add_material(s, fl), wm = add_material(s, w), gm = add_material(s, g);
  s.objects.push_back(quad({-4, -4, 0}, {4, -4, 0}, {4, 4, 0}, {-4, 4, 0}, fm));
  s.objects.back().name = "floor";
  s.objects.push_back(box_mesh({-0.6, 0.0, 0.0}, {-0.05, 0.002, 0.3}, wm, "wall"));
  s.objects.push_back(box_mesh({0.05, -0.1, 0.0}, {0.5, -0.098, 0.25}, gm, "pane"));
  Light l;
  l.position = {-0.1, 3.5, 0.9};  // behind the wall and the pane, low
  l.color = dvec3(1.0);
  s.lights.push_back(l);
  return s;
}

// Contact shadows: spheres resting on a plane (touching it at one point) and touching each other,
// a glossy and a glass one among them, the light high and to the side. Near each contact point
// the shadow ray from the floor (or from a neighbour) meets the other surface within a tiny
// distance: offsets larger than that lose the contact shadow (leaks), too small ones leave acne.
Scene contact() {
  Scene s;
  s.name = "contact";
  s.width = 160; s.height = 120;
  s.camera.from = {0.0, -3.0, 1.2};
  s.camera.at = {0.0, 0.0, 0.35};
  s.camera.up = {0, 0, 1};
  s.camera.fov_deg = 38;
  s.ambient = dvec3(0.05);
  s.background = {0.3, 0.4, 0.55};
  Material fl; fl.name = "floor"; fl.color = dvec3(0.75);
  Material b; b.name = "ball"; b.color = {0.3, 0.5, 0.8};
  Material g; g.name = "glossy"; g.kind = MaterialKind::phong; g.color = {0.8, 0.6, 0.3}; g.kd = 0.5; g.ks = 0.5; g.exponent = 40;
  Material gl; gl.name = "glass"; gl.kind = MaterialKind::dielectric; gl.ior = 1.5;
  const int fm = add_material(s, fl), bm = add_material(s, b), gm = add_material(s, g), glm_ = add_material(s, gl);
  s.objects.push_back(quad({-4, -4, 0}, {4, -4, 0}, {4, 4, 0}, {-4, 4, 0}, fm));
  s.objects.back().name = "floor";
  const double r = 0.35;
  s.objects.push_back(sphere({-0.35, 0.0, r}, r, bm));
  s.objects.push_back(sphere({0.35, 0.0, r}, r, gm));   // touches the first at (0, 0, r)
  s.objects.push_back(sphere({0.0, -0.6062177826491071, r}, r, glm_));  // touches both (centres 2r apart)
  s.objects.push_back(sphere({0.0, 0.0, 2 * r + 0.2}, 0.2, bm));  // on top of the first two? (resting on their contact line)
  s.objects.back().center.z = r + std::sqrt((r + 0.2) * (r + 0.2) - 0.35 * 0.35);
  for (std::size_t i = 1; i < s.objects.size(); ++i) s.objects[i].name = "sphere " + std::to_string(i);
  Light l;
  l.position = {1.5, -1.0, 4.0};
  l.color = dvec3(1.0);
  s.lights.push_back(l);
  return s;
}

// False occlusion by neighbours: a corrugated surface (V-grooves, 2 x 32 x 32 triangles sharing
// their edges) seen at a grazing angle along the grooves and lit from the side. Near a groove's
// valley the two facets meet at a concave fold: an origin that moves sideways instead of along
// the normal ends up behind the other facet, and its shadow ray is blocked by that neighbour where
// the exact point sees the light. rtg6 does exactly that away from the origin (try
// --scene-offset 1e3,1e3,0): its steps are ULPs of each coordinate, so a large x moves far while a
// small z barely does. Unoffset origins (none) show acne on every facet.
Scene grazing() {
  Scene s;
  s.name = "grazing";
  s.width = 160; s.height = 120;
  s.camera.from = {0.15, -2.4, 0.35};
  s.camera.at = {0.0, 0.0, 0.0};
  s.camera.up = {0, 0, 1};
  s.camera.fov_deg = 38;
  s.ambient = dvec3(0.03);
  s.background = {0.2, 0.25, 0.35};
  Material m; m.name = "surface"; m.color = {0.7, 0.7, 0.65};
  const int mm = add_material(s, m);
  Object o;
  o.kind = ShapeKind::mesh;
  o.material = mm;
  o.name = "corrugated surface";
  const int nx = 32, ny = 32;
  auto z = [](int i) { return (i % 2) ? 0.06 : 0.0; };  // valleys at even columns, ridges at odd
  auto P = [&](int i, int j) { return dvec3(-2 + 4.0 * i / nx, -2 + 4.0 * j / ny, z(i)); };
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const dvec3 a = P(i, j), b = P(i + 1, j), c = P(i + 1, j + 1), d = P(i, j + 1);
      for (const dvec3& v : {a, b, c, a, c, d}) o.triangles.push_back(v);
    }
  s.objects.push_back(o);
  Light l;
  l.position = {3.0, -1.0, 1.6};  // to the side, above: both facets of a groove lit, the valleys' folds concave
  l.color = dvec3(1.0);
  s.lights.push_back(l);
  return s;
}

// A height field (2D DDA + bilinear cells) under a low sun, with a mirror sphere resting on it:
// self-shadowing across cells at grazing angles and reflections off the terrain.
Scene terrain() {
  Scene s;
  s.name = "terrain";
  s.width = 160; s.height = 120;
  s.camera.from = {-1.8, -2.6, 1.1};
  s.camera.at = {0.0, 0.0, 0.1};
  s.camera.up = {0, 0, 1};
  s.camera.fov_deg = 40;
  s.ambient = dvec3(0.05);
  s.background = {0.35, 0.45, 0.6};
  Material rock; rock.name = "terrain"; rock.color = {0.7, 0.62, 0.5};
  Material mir; mir.name = "mirror"; mir.kind = MaterialKind::mirror; mir.tint = dvec3(0.9);
  const int rm = add_material(s, rock), mm = add_material(s, mir);
  Object t;
  t.name = "terrain";
  t.kind = ShapeKind::heightfield;
  t.material = rm;
  t.hf = detail::fractal_heightfield(5, -2, -2, 4, 0.5, 0.55, 3);
  s.objects.push_back(t);
  const auto& hf = s.objects[0].hf;
  const int i = hf.nx / 2, j = hf.ny / 2;
  const double z = hf.h[std::size_t(j) * (hf.nx + 1) + i];
  s.objects.push_back(sphere({hf.x0 + i * hf.sx, hf.y0 + j * hf.sy, z + 0.3}, 0.3, mm));
  s.objects.back().name = "mirror sphere";
  Light l;
  l.position = {-6.0, 4.0, 1.6};  // a low sun
  l.color = dvec3(1.0);
  s.lights.push_back(l);
  return s;
}

// Far from the origin: the contact scene's floor and one sphere, moved to x = 1e7. In f32 a ULP
// there is 1, larger than the features: the sphere is faceted, the shadow speckled, and the
// precision check warns that the scene is beyond what f32 resolves.
Scene far() {
  Scene s = contact();
  s.name = "far";
  s.objects.resize(2);
  transform_scene(s, 1.0, {1e7, 0, 0});
  return s;
}
}  // namespace

std::vector<std::string> builtin_names() {
  return {"balls", "mount", "cornell", "dof", "motion", "softshadow", "thin", "contact", "grazing", "terrain", "far"};
}

Scene builtin_scene(const std::string& name, int size) {
  if (name == "balls") {
    if (size > 6) throw SceneError("builtin:balls", 0, "size", "size factor above 6 (5.3M spheres) refused");
    return balls(size < 0 ? 4 : size);
  }
  if (name == "mount") {
    if (size > 11) throw SceneError("builtin:mount", 0, "size", "levels above 11 refused");
    return mount(size < 0 ? 7 : size);
  }
  if (name == "cornell") return cornell();
  if (name == "dof") return dof();
  if (name == "motion") return motion();
  if (name == "softshadow") return softshadow();
  if (name == "thin") return thin();
  if (name == "contact") return contact();
  if (name == "grazing") return grazing();
  if (name == "terrain") return terrain();
  if (name == "far") return far();
  std::string list;
  for (const auto& n : builtin_names()) list += (list.empty() ? "" : ", ") + n;
  throw SceneError("builtin:" + name, 0, "", "unknown built-in scene (" + list + ")");
}

}  // namespace isect::render
