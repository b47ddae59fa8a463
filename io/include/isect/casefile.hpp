// isect/casefile.hpp — the case-file format (tests/data/cases/README.md): one CSV reader and
// writer shared by eval, explain, fuzz and the tests.
//
// A case file is CSV with a header: `id`, the ray `ox,oy,oz,dx,dy,dz,tmin,tmax`, then the shape's
// columns; any further named columns (a campaign's `kind,class,hit,t`, say) are kept as text.
// Numbers are float32: C99 hex floats must be exactly representable in float32 (an inexact one is
// an error, not silently rounded); decimal input is rounded to nearest; `nan`, `inf`, `-inf` are
// accepted. Empty lines and lines starting with `#` are skipped. Every error names the file, the
// line and the column.
#pragma once

#include <cstddef>
#include <fstream>
#include <iosfwd>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "isect/registry.hpp"
#include "isect/types.hpp"

namespace isect::io {

struct CaseRow {
  Primitive primitive = Primitive::triangle;  // set by the reader and by set_shape
  std::string id;
  std::size_t line = 0;             // 1-based line in the file it came from
  float ray[8] = {};                // ox oy oz dx dy dz tmin tmax
  float shape[12] = {};             // the primitive's shape columns, in file order
  std::vector<std::string> extra;   // trailing columns after the shape, as text
};

std::optional<Primitive> parse_primitive(std::string_view name);
int shape_columns(Primitive p);                    // 9, 6, 4, 12
std::vector<std::string> case_columns(Primitive p);  // id, ray columns, shape columns

Ray<float> ray_of(const CaseRow& r);
Triangle<float> triangle_of(const CaseRow& r);
Box<float> box_of(const CaseRow& r);
Sphere<float> sphere_of(const CaseRow& r);
Patch<float> patch_of(const CaseRow& r);
// The inverse: fill a row's numbers from typed inputs.
void set_ray(CaseRow& r, const Ray<float>& ray);
void set_shape(CaseRow& r, const Triangle<float>& s);
void set_shape(CaseRow& r, const Box<float>& s);
void set_shape(CaseRow& r, const Sphere<float>& s);
void set_shape(CaseRow& r, const Patch<float>& s);

struct CaseFileError : std::runtime_error {
  std::string file;
  std::size_t line = 0, column = 0;  // 1-based; column 0 when the whole line is at fault
  CaseFileError(std::string file, std::size_t line, std::size_t column, const std::string& what);
};

// Parse one float32 field; throws std::invalid_argument with the reason.
float parse_float32(std::string_view text);

// A streaming reader: nothing is held but the current line.
class CaseReader {
 public:
  // path "-" reads standard input. Reads and checks the header; throws CaseFileError.
  CaseReader(const std::string& path, Primitive p);
  // Reads from `in` (not owned), named `name` in errors (the case-file fuzz target's entry).
  CaseReader(std::istream& in, const std::string& name, Primitive p);
  // Reads the next case; false at the end of the file. Throws CaseFileError on a malformed line.
  bool next(CaseRow& row);
  const std::vector<std::string>& extra_columns() const { return extra_; }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  Primitive prim_;
  std::unique_ptr<std::ifstream> file_;
  std::istream* in_ = nullptr;
  std::size_t line_no_ = 0;
  std::vector<std::string> extra_;
  void read_header();
};

std::vector<CaseRow> read_case_file(const std::string& path, Primitive p);

// Parse a single case from text: the same columns as a case file, comma-separated, with or
// without the id (explain's command line). `source` names it in errors.
CaseRow parse_case_line(std::string_view text, Primitive p, const std::string& source, bool has_id);

// C99 hex float (%a), exact. Non-finite values print as nan, inf, -inf.
std::string hex(float x);
std::string hex(double x);

void write_case_header(std::ostream& out, Primitive p, const std::vector<std::string>& extra_cols = {});
void write_case_row(std::ostream& out, const CaseRow& row);

// `<primitive>.expected.csv`: id,family,class,t
struct Expected {
  std::string id, family, cls;
  bool has_t = false;
  float t = 0;
};
std::vector<Expected> read_expected_file(const std::string& path);

// Split one CSV line (no quoting: the format has none) into fields.
std::vector<std::string_view> split_csv(std::string_view line);

}  // namespace isect::io
