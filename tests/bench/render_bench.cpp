// `isect bench render` (bench/src/render_bench.cpp): the tracer as `isect render` runs it beside
// Embree 3 on the same scenes and rays.
#include <catch2/catch.hpp>

#include <iostream>
#include <sstream>

#include "isect/render_bench.hpp"

using namespace isect;

TEST_CASE("run_render_bench: our tracer and Embree agree on the eye-ray hits of SPD balls") {
  RenderBenchOptions b;
  b.width = b.height = 48;
  b.size_factor = 2;
  b.format = "csv";
  std::ostringstream out;
  CHECK(run_render_bench(b, out) == 0);
  INFO(out.str());
  CHECK(out.str().find("embree3") != std::string::npos);
}

TEST_CASE("run_render_bench: SPD balls 512x512, 2 threads, isect vs Embree", "[.][bench]") {
  std::ostringstream out;
  CHECK(run_render_bench(RenderBenchOptions{}, out) == 0);
  std::cout << out.str();
}
