// cli/options.hpp — numeric options through the one checked parser (isect/numbers.hpp).
// CLI11's own conversion wraps `-5` into 2^64 - 5 and clamps 2^64 to UINT64_MAX; these read the
// text themselves, so a negative, overflowing, non-finite or out-of-range value is a usage error
// (exit 2) naming the option and the allowed range.
#pragma once

#include <CLI/CLI.hpp>

#include <cstdint>
#include <string>

namespace isect::cli {

CLI::Option* add_unsigned(CLI::App* app, const std::string& name, std::uint64_t& v, std::uint64_t lo,
                          std::uint64_t hi, const std::string& help);
CLI::Option* add_size(CLI::App* app, const std::string& name, std::size_t& v, std::size_t lo, std::size_t hi,
                      const std::string& help);
CLI::Option* add_int(CLI::App* app, const std::string& name, int& v, int lo, int hi, const std::string& help);
CLI::Option* add_real(CLI::App* app, const std::string& name, double& v, double lo, double hi,
                      const std::string& help);
// Worker threads: 0 (all cores) up to io::max_threads().
CLI::Option* add_threads(CLI::App* app, const std::string& name, int& v, const std::string& help);
// A seed: any 64-bit unsigned integer.
CLI::Option* add_seed(CLI::App* app, const std::string& name, std::uint64_t& v, const std::string& help);

}  // namespace isect::cli
