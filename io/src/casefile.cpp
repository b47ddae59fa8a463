#include "isect/casefile.hpp"

#include "isect/hexfloat.hpp"
#include "isect/numbers.hpp"

#include <sys/stat.h>

#include <cerrno>
#include <cstring>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <sstream>

namespace isect::io {
namespace {

const char* const kRayCols[8] = {"ox", "oy", "oz", "dx", "dy", "dz", "tmin", "tmax"};

std::vector<std::string> shape_names(Primitive p) {
  switch (p) {
    case Primitive::triangle: return {"ax", "ay", "az", "bx", "by", "bz", "cx", "cy", "cz"};
    case Primitive::box: return {"minx", "miny", "minz", "maxx", "maxy", "maxz"};
    case Primitive::sphere: return {"cx", "cy", "cz", "r"};
    case Primitive::patch:
      return {"p00x", "p00y", "p00z", "p10x", "p10y", "p10z",
              "p01x", "p01y", "p01z", "p11x", "p11y", "p11z"};
  }
  return {};
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

std::string lower(std::string_view s) {
  std::string r(s);
  for (char& c : r) c = char(std::tolower(static_cast<unsigned char>(c)));
  return r;
}

vec3<float> v3(const float* p) { return {p[0], p[1], p[2]}; }

// std::getline with a cap: a file without newlines (/dev/zero) is an error after kMaxLineBytes,
// not a string that grows until memory runs out.
bool read_line(std::istream& in, std::string& line, const std::string& path, std::size_t line_no) {
  line.clear();
  std::streambuf* sb = in.rdbuf();
  for (;;) {
    const int c = sb->sbumpc();
    if (c == std::char_traits<char>::eof()) {
      in.setstate(std::ios::eofbit);
      return !line.empty();
    }
    if (c == '\n') return true;
    if (line.size() >= kMaxLineBytes)
      throw CaseFileError(path, line_no, 0, "line longer than " + std::to_string(kMaxLineBytes) + " bytes");
    line.push_back(char(c));
  }
}

// A case id is printable text: a NUL or escape byte would be echoed into every output.
void check_id(std::string_view id, const std::string& file, std::size_t line) {
  if (id.empty()) throw CaseFileError(file, line, 1, "column 1 (id): empty case id");
  for (char ch : id) {
    const unsigned char u = static_cast<unsigned char>(ch);
    if (u < 0x20 || u == 0x7f)
      throw CaseFileError(file, line, 1, "column 1 (id): " + quoted(id) + " holds a control character");
  }
}

void fill_numbers(CaseRow& row, const std::vector<std::string_view>& f, std::size_t first,
                  Primitive p, const std::string& file, std::size_t line) {
  const auto cols = case_columns(p);
  const std::size_t n = 8 + std::size_t(shape_columns(p));
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t fi = first + k;
    try {
      float v = parse_float32(f[fi]);
      if (k < 8) row.ray[k] = v; else row.shape[k - 8] = v;
    } catch (const std::invalid_argument& e) {
      throw CaseFileError(file, line, fi + 1,
                          "column " + std::to_string(fi + 1) + " (" + cols[k + 1] + "): " + e.what());
    }
  }
}

}  // namespace

CaseFileError::CaseFileError(std::string f, std::size_t l, std::size_t c, const std::string& what)
    : std::runtime_error(f + ":" + std::to_string(l) + (c ? ":" + std::to_string(c) : std::string()) +
                         ": " + what),
      file(std::move(f)), line(l), column(c) {}

std::optional<Primitive> parse_primitive(std::string_view name) {
  for (Primitive p : {Primitive::triangle, Primitive::box, Primitive::sphere, Primitive::patch})
    if (name == primitive_name(p)) return p;
  return std::nullopt;
}

int shape_columns(Primitive p) { return int(shape_names(p).size()); }

std::vector<std::string> case_columns(Primitive p) {
  std::vector<std::string> c{"id"};
  for (const char* r : kRayCols) c.emplace_back(r);
  for (auto& s : shape_names(p)) c.push_back(s);
  return c;
}

Ray<float> ray_of(const CaseRow& r) { return {v3(r.ray), v3(r.ray + 3), r.ray[6], r.ray[7]}; }
Triangle<float> triangle_of(const CaseRow& r) { return {v3(r.shape), v3(r.shape + 3), v3(r.shape + 6)}; }
Box<float> box_of(const CaseRow& r) { return {v3(r.shape), v3(r.shape + 3)}; }
Sphere<float> sphere_of(const CaseRow& r) { return {v3(r.shape), r.shape[3]}; }
Patch<float> patch_of(const CaseRow& r) {
  return {v3(r.shape), v3(r.shape + 3), v3(r.shape + 6), v3(r.shape + 9)};
}

static void put3(float* p, const vec3<float>& v) { p[0] = v.x; p[1] = v.y; p[2] = v.z; }
void set_ray(CaseRow& r, const Ray<float>& ray) {
  put3(r.ray, ray.o); put3(r.ray + 3, ray.d); r.ray[6] = ray.tmin; r.ray[7] = ray.tmax;
}
void set_shape(CaseRow& r, const Triangle<float>& s) {
  r.primitive = Primitive::triangle; put3(r.shape, s.a); put3(r.shape + 3, s.b); put3(r.shape + 6, s.c); }
void set_shape(CaseRow& r, const Box<float>& s) {
  r.primitive = Primitive::box; put3(r.shape, s.lo); put3(r.shape + 3, s.hi); }
void set_shape(CaseRow& r, const Sphere<float>& s) {
  r.primitive = Primitive::sphere; put3(r.shape, s.c); r.shape[3] = s.r; }
void set_shape(CaseRow& r, const Patch<float>& s) {
  r.primitive = Primitive::patch;
  put3(r.shape, s.p00); put3(r.shape + 3, s.p10); put3(r.shape + 6, s.p01); put3(r.shape + 9, s.p11);
}

float parse_float32(std::string_view text) {
  const std::string_view t = trim(text);
  if (t.empty()) throw std::invalid_argument("empty number");
  const std::string s(t);
  const std::string l = lower(s);
  if (l == "nan" || l == "+nan" || l == "-nan") return std::nanf("");
  if (l == "inf" || l == "+inf" || l == "infinity" || l == "+infinity") return INFINITY;
  if (l == "-inf" || l == "-infinity") return -INFINITY;
  if (s.find('\0') != std::string::npos) throw std::invalid_argument("bad number " + quoted(s));
  const bool is_hex = l.find("0x") != std::string::npos;
  char* end = nullptr;
  errno = 0;
  if (is_hex) {
    const double d = std::strtod(s.c_str(), &end);
    if (end != s.c_str() + s.size()) throw std::invalid_argument("bad number " + quoted(s));
    const float f = static_cast<float>(d);
    if (!std::isfinite(d) || static_cast<double>(f) != d)
      throw std::invalid_argument("hex float " + quoted(s) + " is not exactly representable in float32");
    return f;
  }
  // Decimal: strtof rounds correctly to nearest float (ERANGE on overflow gives +-inf: refuse it,
  // since the text did not say inf; underflow to a subnormal or zero is the correct rounding).
  const float f = std::strtof(s.c_str(), &end);
  if (end != s.c_str() + s.size() || end == s.c_str()) throw std::invalid_argument("bad number " + quoted(s));
  if (std::isinf(f)) throw std::invalid_argument("number " + quoted(s) + " overflows float32");
  return f;
}

std::vector<std::string_view> split_csv(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = line.find(',', start);
    if (comma == std::string_view::npos) {
      out.push_back(line.substr(start));
      return out;
    }
    out.push_back(line.substr(start, comma - start));
    start = comma + 1;
  }
}

CaseReader::CaseReader(const std::string& path, Primitive p) : path_(path), prim_(p) {
  if (path == "-") {
    in_ = &std::cin;
    path_ = "<stdin>";
  } else {
    struct stat st {};
    if (::stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode))
      throw CaseFileError(path, 0, 0, "cannot open case file: it is a directory");
    errno = 0;
    file_ = std::make_unique<std::ifstream>(path);
    if (!*file_)
      throw CaseFileError(path, 0, 0, std::string("cannot open case file: ") +
                                          (errno ? std::strerror(errno) : "unknown reason"));
    in_ = file_.get();
  }
  read_header();
}

CaseReader::CaseReader(std::istream& in, const std::string& name, Primitive p) : path_(name), prim_(p), in_(&in) {
  read_header();
}

void CaseReader::read_header() {
  const Primitive p = prim_;
  std::string header;
  while (read_line(*in_, header, path_, line_no_ + 1)) {
    ++line_no_;
    if (line_no_ == 1 && header.rfind("\xEF\xBB\xBF", 0) == 0) header.erase(0, 3);  // a UTF-8 byte-order mark
    const auto t = trim(header);
    if (!t.empty() && t.front() != '#') break;
    header.clear();
  }
  if (trim(header).empty()) throw CaseFileError(path_, line_no_, 0, "empty case file: no header line");
  const auto fields = split_csv(trim(header));
  const auto want = case_columns(p);
  for (std::size_t k = 0; k < want.size(); ++k) {
    if (k >= fields.size())
      throw CaseFileError(path_, line_no_, k + 1,
                          "header: missing column " + std::to_string(k + 1) + " '" + want[k] +
                              "' (a " + primitive_name(p) + " case file has " +
                              std::to_string(want.size()) + " columns)");
    if (trim(fields[k]) != want[k])
      throw CaseFileError(path_, line_no_, k + 1,
                          "header: column " + std::to_string(k + 1) + " is " + quoted(trim(fields[k])) +
                              ", expected '" + want[k] + "' for a " + primitive_name(p) + " case file");
  }
  for (std::size_t k = want.size(); k < fields.size(); ++k) extra_.emplace_back(trim(fields[k]));
}

bool CaseReader::next(CaseRow& row) {
  std::string line;
  while (read_line(*in_, line, path_, line_no_ + 1)) {
    ++line_no_;
    const auto t = trim(line);
    if (t.empty() || t.front() == '#') continue;
    const auto fields = split_csv(t);
    const std::size_t need = 1 + 8 + std::size_t(shape_columns(prim_));
    const std::size_t total = need + extra_.size();
    if (fields.size() < need) {
      const auto cols = case_columns(prim_);
      throw CaseFileError(path_, line_no_, fields.size() + 1,
                          "missing column " + std::to_string(fields.size() + 1) + " (" +
                              cols[fields.size()] + "): the line has " + std::to_string(fields.size()) +
                              " fields, expected " + std::to_string(total));
    }
    if (fields.size() > total)
      throw CaseFileError(path_, line_no_, total + 1,
                          "too many fields: " + std::to_string(fields.size()) + ", the header has " +
                              std::to_string(total));
    row.primitive = prim_;
    row.id = std::string(trim(fields[0]));
    check_id(row.id, path_, line_no_);
    row.line = line_no_;
    fill_numbers(row, fields, 1, prim_, path_, line_no_);
    row.extra.clear();
    for (std::size_t k = need; k < fields.size(); ++k) row.extra.emplace_back(trim(fields[k]));
    row.extra.resize(extra_.size());
    return true;
  }
  return false;
}

std::vector<CaseRow> read_case_file(const std::string& path, Primitive p) {
  CaseReader reader(path, p);
  std::vector<CaseRow> rows;
  CaseRow row;
  while (reader.next(row)) rows.push_back(row);
  return rows;
}

CaseRow parse_case_line(std::string_view text, Primitive p, const std::string& source, bool has_id) {
  const auto t = trim(text);
  const auto fields = split_csv(t);
  const std::size_t nums = 8 + std::size_t(shape_columns(p));
  const std::size_t need = nums + (has_id ? 1 : 0);
  if (fields.size() != need)
    throw CaseFileError(source, 1, 0,
                        "expected " + std::to_string(need) + " comma-separated fields (" +
                            (has_id ? "id," : "") + "ox,oy,oz,dx,dy,dz,tmin,tmax, then " +
                            std::to_string(shape_columns(p)) + " " + primitive_name(p) +
                            " columns), got " + std::to_string(fields.size()));
  CaseRow row;
  row.primitive = p;
  row.line = 1;
  std::vector<std::string_view> f = fields;
  if (has_id) {
    row.id = std::string(trim(fields[0]));
    check_id(row.id, source, 1);
  } else {
    row.id = "case";
    f.insert(f.begin(), std::string_view("case"));
  }
  fill_numbers(row, f, 1, p, source, 1);
  return row;
}

std::string hex(float x) {
  char buf[kHexScratch];
  return std::string(buf, format_hex(buf, x));
}
std::string hex(double x) {
  char buf[kHexScratch];
  return std::string(buf, format_hex(buf, x));
}

void write_case_header(std::ostream& out, Primitive p, const std::vector<std::string>& extra_cols) {
  const auto cols = case_columns(p);
  for (std::size_t k = 0; k < cols.size(); ++k) out << (k ? "," : "") << cols[k];
  for (auto& e : extra_cols) out << ',' << e;
  out << '\n';
}

void write_case_row(std::ostream& out, const CaseRow& row) {
  out << row.id;
  for (float v : row.ray) out << ',' << hex(v);
  for (int k = 0; k < shape_columns(row.primitive); ++k) out << ',' << hex(row.shape[k]);
  for (auto& e : row.extra) out << ',' << e;
  out << '\n';
}

std::vector<Expected> read_expected_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw CaseFileError(path, 0, 0, "cannot open expected-answers file");
  std::vector<Expected> out;
  std::string line;
  std::size_t n = 0;
  bool header = true;
  while (std::getline(in, line)) {
    ++n;
    const auto t = trim(line);
    if (t.empty() || t.front() == '#') continue;
    const auto f = split_csv(t);
    if (header) {
      if (f.size() < 4 || trim(f[0]) != "id" || trim(f[1]) != "family" || trim(f[2]) != "class" || trim(f[3]) != "t")
        throw CaseFileError(path, n, 0, "header: expected 'id,family,class,t'");
      header = false;
      continue;
    }
    if (f.size() < 4) throw CaseFileError(path, n, f.size() + 1, "missing column");
    Expected e;
    e.id = std::string(trim(f[0]));
    e.family = std::string(trim(f[1]));
    e.cls = std::string(trim(f[2]));
    if (!trim(f[3]).empty()) {
      try {
        e.t = parse_float32(f[3]);
      } catch (const std::invalid_argument& ex) {
        throw CaseFileError(path, n, 4, std::string("column 4 (t): ") + ex.what());
      }
      e.has_t = true;
    }
    out.push_back(e);
  }
  return out;
}

}  // namespace isect::io
