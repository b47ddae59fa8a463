#include "options.hpp"

#include <limits>
#include <stdexcept>

#include "isect/numbers.hpp"

namespace isect::cli {
namespace {

// The option's long name as the user typed it ("--cases"), for messages.
std::string shown(const std::string& names) {
  std::string best;
  std::size_t start = 0;
  while (start <= names.size()) {
    const std::size_t comma = names.find(',', start);
    const std::string n = names.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    if (best.empty() || n.size() > best.size()) best = n;
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  if (!best.empty() && best[0] != '-') best = (best.size() == 1 ? "-" : "--") + best;
  return best;
}

template <class F> CLI::Option* add_checked(CLI::App* app, const std::string& name, const std::string& help, F parse) {
  const std::string label = shown(name);
  return app
      ->add_option_function<std::string>(
          name,
          [label, parse](const std::string& text) {
            try {
              parse(text);
            } catch (const std::invalid_argument& e) {
              throw CLI::ValidationError(label, e.what());
            }
          },
          help)
      ->type_name("");
}

}  // namespace

CLI::Option* add_unsigned(CLI::App* app, const std::string& name, std::uint64_t& v, std::uint64_t lo,
                          std::uint64_t hi, const std::string& help) {
  return add_checked(app, name, help, [&v, lo, hi](const std::string& t) { v = io::parse_unsigned(t, lo, hi); })
      ->type_name("UINT");
}
CLI::Option* add_size(CLI::App* app, const std::string& name, std::size_t& v, std::size_t lo, std::size_t hi,
                      const std::string& help) {
  return add_checked(app, name, help, [&v, lo, hi](const std::string& t) { v = std::size_t(io::parse_unsigned(t, lo, hi)); })
      ->type_name("UINT");
}
CLI::Option* add_int(CLI::App* app, const std::string& name, int& v, int lo, int hi, const std::string& help) {
  return add_checked(app, name, help, [&v, lo, hi](const std::string& t) { v = int(io::parse_integer(t, lo, hi)); })
      ->type_name("INT");
}
CLI::Option* add_real(CLI::App* app, const std::string& name, double& v, double lo, double hi,
                      const std::string& help) {
  return add_checked(app, name, help, [&v, lo, hi](const std::string& t) { v = io::parse_real(t, lo, hi); })
      ->type_name("NUMBER");
}
CLI::Option* add_threads(CLI::App* app, const std::string& name, int& v, const std::string& help) {
  return add_int(app, name, v, 0, io::max_threads(),
                 help + " (at most " + std::to_string(io::max_threads()) + ": " +
                     std::to_string(io::kThreadsPerCore) + " per hardware thread)");
}
CLI::Option* add_seed(CLI::App* app, const std::string& name, std::uint64_t& v, const std::string& help) {
  return add_unsigned(app, name, v, 0, std::numeric_limits<std::uint64_t>::max(), help);
}

}  // namespace isect::cli
