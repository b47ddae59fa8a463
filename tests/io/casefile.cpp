// GCC 12 warns on std::string's operator+ with a literal at -O2 (a false positive, GCC PR 105651:
// it sees the small-string buffer as the destination of the whole copy).
#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ == 12
#pragma GCC diagnostic ignored "-Wstringop-overflow"
#endif
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>

#include "isect/casefile.hpp"
#include "isect/hexfloat.hpp"

using namespace isect;
using namespace isect::io;

namespace {
std::string write_temp(const std::string& name, const std::string& text) {
  const std::string path = "/tmp/isect_test_" + std::to_string(::getpid()) + "_" + name;  // pid: ctest runs cases in parallel
  std::ofstream(path) << text;
  return path;
}
const char* kTriHeader = "id,ox,oy,oz,dx,dy,dz,tmin,tmax,ax,ay,az,bx,by,bz,cx,cy,cz\n";
}  // namespace

TEST_CASE("io::parse_float32: hex floats must be float32-exact", "[io]") {
  CHECK(parse_float32("0x1.8p-3") == 0.1875f);
  CHECK(parse_float32("0x1.fffffe0000000p+127") == 3.40282347e38f);
  CHECK(parse_float32("-0x0.0p+0") == 0.0f);
  CHECK(std::signbit(parse_float32("-0x0.0p+0")));
  CHECK(parse_float32("0x1p-149") == std::nextafter(0.0f, 1.0f));  // smallest subnormal
  CHECK_THROWS_WITH(parse_float32("0x1.0000001p+0"), Catch::Contains("not exactly representable"));
  CHECK_THROWS_WITH(parse_float32("0x1p+200"), Catch::Contains("not exactly representable"));
}

TEST_CASE("io::parse_float32: decimals round to nearest float32", "[io]") {
  CHECK(parse_float32("0.1") == 0.1f);
  CHECK(parse_float32(" 2.5 ") == 2.5f);
  CHECK(parse_float32("1e-50") == 0.0f);
  CHECK_THROWS_WITH(parse_float32("1e50"), Catch::Contains("overflows"));
}

TEST_CASE("io::parse_float32: nan, inf and garbage", "[io]") {
  CHECK(std::isnan(parse_float32("nan")));
  CHECK(parse_float32("inf") == INFINITY);
  CHECK(parse_float32("-inf") == -INFINITY);
  CHECK_THROWS_WITH(parse_float32("1.5x"), Catch::Contains("bad number"));
  CHECK_THROWS_WITH(parse_float32(""), Catch::Contains("empty"));
  CHECK_THROWS(parse_float32("abc"));
}

TEST_CASE("io::hex: round-trips every float exactly", "[io]") {
  for (float f : {0.0f, -0.0f, 1.0f, 0.1f, 3.40282347e38f, 1e-45f, -123.456f}) {
    const float back = parse_float32(hex(f));
    CHECK(back == f);
    CHECK(std::signbit(back) == std::signbit(f));
  }
  CHECK(hex(0.1875f) == "0x1.8p-3");
  CHECK(hex(std::nanf("")) == "nan");
}

namespace {
// printf's "%a", with the case-file spelling of non-finite values.
std::string printf_hex(double x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%a", x);
  return buf;
}
std::string mine(double x) {
  char buf[kHexScratch];
  return std::string(buf, format_hex(buf, x));
}
std::string mine(float x) {
  char buf[kHexScratch];
  return std::string(buf, format_hex(buf, x));
}
std::uint64_t splitmix(std::uint64_t& s) {
  std::uint64_t z = (s += 0x9e3779b97f4a7c15ull);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}
}  // namespace

TEST_CASE("io::format_hex: the same text as printf %a on random doubles and floats", "[io]") {
  // Special values first: zeros, the subnormal ends, the normal ends, infinities, NaNs.
  for (double x : {0.0, -0.0, 0x1p-1074, -0x1p-1074, 0x0.fffffffffffffp-1022, 0x1p-1022, 1.0, -1.5,
                   0x1.fffffffffffffp+1023, -0x1.fffffffffffffp+1023, 0x1p-149, 0x1.fffffep+127,
                   HUGE_VAL, -HUGE_VAL, std::nan(""), -std::nan("")}) {
    INFO(printf_hex(x));
    CHECK(mine(x) == printf_hex(x));
  }
  for (float f : {0.0f, -0.0f, 0x1p-149f, -0x1p-149f, 0x1.fffffcp-127f, 0x1p-126f, 0x1.fffffep+127f,
                  HUGE_VALF, -HUGE_VALF, std::nanf("")}) {
    INFO(printf_hex(double(f)));
    CHECK(mine(f) == printf_hex(double(f)));
  }
  // Random bit patterns; every second one with a zero exponent field (subnormals), and NaN
  // payloads and infinities come up among the rest.
  std::uint64_t s = 42;
  std::size_t longest = 0, bad = 0;
  for (int i = 0; i < 200000; ++i) {
    std::uint64_t b = splitmix(s);
    if (i % 2) b &= 0x800fffffffffffffull;
    if (i % 64 == 3) b |= 0x7ff0000000000000ull;
    double d;
    std::memcpy(&d, &b, 8);
    std::uint32_t fb = std::uint32_t(splitmix(s));
    if (i % 2) fb &= 0x807fffffu;
    if (i % 64 == 5) fb |= 0x7f800000u;
    float f;
    std::memcpy(&f, &fb, 4);
    const std::string md = mine(d), mf = mine(f);
    longest = std::max({longest, md.size(), mf.size()});
    if (md != printf_hex(d) || mf != printf_hex(double(f))) {
      if (++bad < 5) FAIL_CHECK(md << " / " << printf_hex(d) << " ; " << mf << " / " << printf_hex(double(f)));
    }
  }
  CHECK(bad == 0);
  CHECK(longest <= std::size_t(kHexMaxChars));
  // And io::hex (which uses it) still reads back bit for bit.
  for (int i = 0; i < 20000; ++i) {
    std::uint32_t fb = std::uint32_t(splitmix(s));
    float f;
    std::memcpy(&f, &fb, 4);
    if (!std::isfinite(f)) continue;
    const float back = parse_float32(hex(f));
    std::uint32_t bb;
    std::memcpy(&bb, &back, 4);
    REQUIRE(bb == fb);
  }
}

TEST_CASE("io::CaseReader: reads rows, keeps trailing columns", "[io]") {
  const auto path = write_temp("ok.csv", std::string("# a comment\n") +
                                             "id,ox,oy,oz,dx,dy,dz,tmin,tmax,ax,ay,az,bx,by,bz,cx,cy,cz,kind\n"
                                             "c1,0,0,-1,0,0,1,0,inf,0x1p-2,0,0,1,0,0,0,1,0,leak\n\n"
                                             "c2,0.5,0.5,-1,0,0,1,0,10,0,0,0,1,0,0,0,1,0,\n");
  CaseReader r(path, Primitive::triangle);
  REQUIRE(r.extra_columns() == std::vector<std::string>{"kind"});
  CaseRow row;
  REQUIRE(r.next(row));
  CHECK(row.id == "c1");
  CHECK(row.line == 3);
  CHECK(row.ray[7] == INFINITY);
  CHECK(row.shape[0] == 0.25f);
  CHECK(row.extra == std::vector<std::string>{"leak"});
  REQUIRE(r.next(row));
  CHECK(row.id == "c2");
  CHECK(row.line == 5);
  CHECK(triangle_of(row).b.x == 1.0f);
  CHECK(!r.next(row));
}

TEST_CASE("io::CaseReader: a wrong header names file, line and column", "[io]") {
  const auto path = write_temp("badhdr.csv", "id,ox,oy,oz,dx,dy,dz,tmin,tmax,ax,ay,az,bx,by,bz,cx,cy,cq\n");
  try {
    CaseReader r(path, Primitive::triangle);
    FAIL("no error");
  } catch (const CaseFileError& e) {
    CHECK(e.file == path);
    CHECK(e.line == 1);
    CHECK(e.column == 18);
    CHECK_THAT(e.what(), Catch::Contains(path + ":1:18") && Catch::Contains("'cq'") && Catch::Contains("'cz'"));
  }
  const auto box = write_temp("boxhdr.csv", kTriHeader);
  CHECK_THROWS_WITH(CaseReader(box, Primitive::box), Catch::Contains(":1:10") && Catch::Contains("minx"));
  CHECK_THROWS_WITH(CaseReader(write_temp("empty.csv", ""), Primitive::box), Catch::Contains("no header"));
  CHECK_THROWS_WITH(CaseReader("/nonexistent/x.csv", Primitive::box), Catch::Contains("cannot open"));
}

TEST_CASE("io::CaseReader: a bad number or missing column names file, line and column", "[io]") {
  const auto bad = write_temp("badnum.csv", std::string(kTriHeader) +
                                                "c1,0,0,-1,0,0,1,0,inf,0,0,0,1,0,0,0,1,0\n"
                                                "c2,0,0,-1,0,zero,1,0,inf,0,0,0,1,0,0,0,1,0\n");
  CaseReader r(bad, Primitive::triangle);
  CaseRow row;
  REQUIRE(r.next(row));
  try {
    r.next(row);
    FAIL("no error");
  } catch (const CaseFileError& e) {
    CHECK(e.line == 3);
    CHECK(e.column == 6);
    CHECK_THAT(e.what(), Catch::Contains(":3:6") && Catch::Contains("(dy)") && Catch::Contains("'zero'"));
  }
  const auto missing = write_temp("missing.csv", std::string(kTriHeader) + "c1,0,0,-1,0,0,1,0,inf,0,0,0,1,0,0,0,1\n");
  CHECK_THROWS_WITH(read_case_file(missing, Primitive::triangle),
                    Catch::Contains(":2:18") && Catch::Contains("missing column 18 (cz)"));
  const auto many = write_temp("many.csv", std::string(kTriHeader) + "c1,0,0,-1,0,0,1,0,inf,0,0,0,1,0,0,0,1,0,7\n");
  CHECK_THROWS_WITH(read_case_file(many, Primitive::triangle), Catch::Contains("too many fields"));
}

TEST_CASE("io::write_case_row: rows written are read back bit for bit", "[io]") {
  CaseRow row;
  row.id = "w1";
  set_ray(row, Ray<float>{{0.1f, -0.0f, 1e-40f}, {1, 2, 3}, 0, 3.40282347e38f});
  set_shape(row, Sphere<float>{{1, 2, 3}, 0.5f});
  std::ostringstream out;
  write_case_header(out, Primitive::sphere);
  write_case_row(out, row);
  const auto path = write_temp("rt.csv", out.str());
  const auto rows = read_case_file(path, Primitive::sphere);
  REQUIRE(rows.size() == 1);
  for (int k = 0; k < 8; ++k) CHECK(std::memcmp(&rows[0].ray[k], &row.ray[k], 4) == 0);
  for (int k = 0; k < 4; ++k) CHECK(rows[0].shape[k] == row.shape[k]);
}

TEST_CASE("io::parse_case_line: one case on a command line", "[io]") {
  const auto row = parse_case_line("0,0,-1,0,0,1,0,inf,0,0,0,1", Primitive::sphere, "<args>", false);
  CHECK(sphere_of(row).r == 1.0f);
  CHECK_THROWS_WITH(parse_case_line("0,0,-1", Primitive::sphere, "<args>", false), Catch::Contains("expected 12"));
  CHECK_THROWS_WITH(parse_case_line("0,0,-1,0,0,1,0,inf,0,0,0,x", Primitive::sphere, "<args>", false),
                    Catch::Contains("(r)"));
}

TEST_CASE("io::read_case_file: the bundled sample suites parse and match their answer files", "[io]") {
  for (const char* prim : {"triangle", "box", "sphere", "patch"}) {
    const std::string base = std::string(ISECT_TEST_DATA) + "/cases/" + prim;
    const auto rows = read_case_file(base + ".csv", *parse_primitive(prim));
    const auto expected = read_expected_file(base + ".expected.csv");
    REQUIRE(rows.size() > 20);
    REQUIRE(rows.size() == expected.size());
    for (std::size_t i = 0; i < rows.size(); ++i) CHECK(rows[i].id == expected[i].id);
  }
}
