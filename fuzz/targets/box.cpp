// libFuzzer target: box methods. Input: float32 bit patterns ox..tmax, minx..maxz (raw).
#include "contracts.hpp"

using namespace isect;
using namespace isect::fuzz_target;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Bytes b{data, size};
  const Ray<float> ray = read_ray(b);
  const Box<float> box{{b.next(), b.next(), b.next()}, {b.next(), b.next(), b.next()}};
  const float v[14] = {ray.o.x, ray.o.y, ray.o.z, ray.d.x, ray.d.y, ray.d.z, ray.tmin, ray.tmax,
                       box.lo.x, box.lo.y, box.lo.z, box.hi.x, box.hi.y, box.hi.z};
  const oracle::Answer exact = oracle::box(ray, box, oracle::kClassOnly);
  const Ray<double> r64 = widen(ray);
  const Box<double> b64{vec3<double>(box.lo), vec3<double>(box.hi)};
  for (const auto& m : box_methods()) {
    check_common(m.info, "f32", m.f32(ray, box), ray, exact, v, 14);
    check_common(m.info, "f64", m.f64(r64, b64), ray, exact, v, 14);  // conservative methods: no miss of an exact hit
  }
  return 0;
}
