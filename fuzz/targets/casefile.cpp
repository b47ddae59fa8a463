// libFuzzer target: the case-file reader (io/casefile.hpp). Input: one byte choosing the primitive
// (mod 4), then the file's text. Every row read has as many numbers as its primitive and a
// printable id; a malformed file is refused with CaseFileError.
#include <sstream>
#include <string>

#include "isect/casefile.hpp"
#include "parsers.hpp"

using namespace isect;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const Primitive prims[4] = {Primitive::triangle, Primitive::box, Primitive::sphere, Primitive::patch};
  const Primitive p = prims[data[0] % 4];
  const std::string text(reinterpret_cast<const char*>(data + 1), size - 1);
  std::istringstream in(text);
  try {
    io::CaseReader reader(in, "<fuzz>", p);
    io::CaseRow row;
    while (reader.next(row)) {
      if (row.id.empty()) fuzz_target::violated("empty id accepted");
      for (char c : row.id)
        if (static_cast<unsigned char>(c) < 0x20) fuzz_target::violated("control character in an id");
      if (row.extra.size() != reader.extra_columns().size()) fuzz_target::violated("extra columns");
    }
  } catch (const io::CaseFileError&) {
  }
  // One case on a command line, as explain reads it.
  try {
    (void)io::parse_case_line(text.substr(0, text.find('\n')), p, "<fuzz>", true);
  } catch (const io::CaseFileError&) {
  }
  return 0;
}
