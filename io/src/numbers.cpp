#include "isect/numbers.hpp"

#include <charconv>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <thread>

namespace isect::io {
std::string quoted(std::string_view t) {
  std::string s;
  for (char c : t.substr(0, 40)) {
    const unsigned char u = static_cast<unsigned char>(c);
    if (u < 0x20 || u == 0x7f) {
      static const char* hex = "0123456789abcdef";
      s += "\\x";
      s += hex[u >> 4];
      s += hex[u & 15];
    } else {
      s += c;
    }
  }
  return "'" + s + (t.size() > 40 ? "...'" : "'");
}

namespace {

template <class T> std::string range_text(T lo, T hi) { return std::to_string(lo) + ".." + std::to_string(hi); }

}  // namespace

std::int64_t parse_integer(std::string_view t, std::int64_t lo, std::int64_t hi) {
  std::int64_t v = 0;
  const char* b = t.data();
  const char* e = b + t.size();
  if (!t.empty() && t[0] == '+') ++b;  // from_chars takes no '+'
  const auto r = std::from_chars(b, e, v);
  if (t.empty() || b == e || r.ptr != e || (r.ec != std::errc() && r.ec != std::errc::result_out_of_range) ||
      (b != t.data() && *b == '-'))
    throw std::invalid_argument(quoted(t) + " is not an integer");
  if (r.ec == std::errc::result_out_of_range || v < lo || v > hi)
    throw std::invalid_argument(quoted(t) + " is out of range (" + range_text(lo, hi) + ")");
  return v;
}

std::uint64_t parse_unsigned(std::string_view t, std::uint64_t lo, std::uint64_t hi) {
  std::uint64_t v = 0;
  const char* b = t.data();
  const char* e = b + t.size();
  if (!t.empty() && t[0] == '+') ++b;
  if (b != e && *b == '-') {
    // A negative number is out of range, not wrapped (CLI11 and strtoull would wrap it).
    std::int64_t s = 0;
    const auto r = std::from_chars(b, e, s);
    if (r.ptr == e && (r.ec == std::errc() || r.ec == std::errc::result_out_of_range) && b == t.data())
      throw std::invalid_argument(quoted(t) + " is out of range (" + range_text(lo, hi) + ")");
    throw std::invalid_argument(quoted(t) + " is not an integer");
  }
  const auto r = std::from_chars(b, e, v);
  if (t.empty() || b == e || r.ptr != e || (r.ec != std::errc() && r.ec != std::errc::result_out_of_range))
    throw std::invalid_argument(quoted(t) + " is not an integer");
  if (r.ec == std::errc::result_out_of_range || v < lo || v > hi)
    throw std::invalid_argument(quoted(t) + " is out of range (" + range_text(lo, hi) + ")");
  return v;
}

double parse_real(std::string_view t, double lo, double hi) {
  const std::string s(t);
  if (s.empty() || s.size() != std::string_view(s.c_str()).size() || std::isspace(static_cast<unsigned char>(s[0])))
    throw std::invalid_argument(quoted(t) + " is not a number");
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(s.c_str(), &end);
  if (end != s.c_str() + s.size()) throw std::invalid_argument(quoted(t) + " is not a number");
  if (!std::isfinite(v))
    throw std::invalid_argument(quoted(t) + (errno == ERANGE ? " overflows a double" : " is not a finite number"));
  if (!(v >= lo && v <= hi)) {
    // The shortest text that reads back as the bound; "> 0" / ">= x" for the open-ended ranges.
    auto shortest = [](double x) {
      char b[40];
      for (int p = 1; p <= 17; ++p) {
        std::snprintf(b, sizeof b, "%.*g", p, x);
        if (std::strtod(b, nullptr) == x) break;
      }
      return std::string(b);
    };
    std::string range;
    if (hi >= 1e300) range = lo > 0 && lo < 1e-300 ? "must be > 0" : "must be >= " + shortest(lo);
    else range = "out of range (" + shortest(lo) + ".." + shortest(hi) + ")";
    throw std::invalid_argument(quoted(t) + (hi >= 1e300 ? ": " : " is ") + range);
  }
  return v;
}

int max_threads() {
  const unsigned hc = std::thread::hardware_concurrency();
  return kThreadsPerCore * int(hc == 0 ? 1 : hc);
}

}  // namespace isect::io
