// isect/numbers.hpp — the one strict text-to-number parser of every option and input file, and
// the documented caps on what an input may ask for.
//
// parse_integer / parse_real read the whole text (no trailing junk, no blanks inside, base 10;
// reals also take hex floats and inf/nan spellings so that the caller's range rejects them with a
// reason). Negative text for an unsigned target, a value that overflows the type, and a value
// outside [lo, hi] are errors: std::invalid_argument with the reason (the caller adds the place).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace isect::io {

std::int64_t parse_integer(std::string_view text, std::int64_t lo, std::int64_t hi);
std::uint64_t parse_unsigned(std::string_view text, std::uint64_t lo, std::uint64_t hi);
// A finite double in [lo, hi] (NaN and infinities are refused whatever the range).
double parse_real(std::string_view text, double lo, double hi);

// Text for an error message: quoted, control bytes (NUL, escapes) as \xNN, cut after 40 bytes.
std::string quoted(std::string_view text);

// Worker threads an option may ask for: kThreadsPerCore per hardware thread of this machine.
constexpr int kThreadsPerCore = 4;
int max_threads();  // kThreadsPerCore * std::thread::hardware_concurrency() (at least 4)

// Caps on what an input may ask for (docs/hostile-input.md lists them with their reasons).
constexpr std::uint64_t kMaxCampaignCases = std::uint64_t(1) << 50;  // ~1e15: years at 10 M/s
constexpr double kMaxCampaignSeconds = 30.0 * 24 * 3600;            // 30 days
constexpr std::size_t kMaxLineBytes = std::size_t(1) << 20;         // one line of a case or scene file
constexpr std::uint64_t kMaxSceneFileBytes = std::uint64_t(1) << 30;  // scene, NFF and OBJ files
constexpr int kMaxImageSide = 1 << 16;                               // --width, --height, resolution
constexpr std::uint64_t kMaxImagePixels = std::uint64_t(1) << 26;   // width x height (~8192^2)
constexpr int kMaxSamples = 1 << 16;        // --spp, --light-samples, --glossy-samples
constexpr int kMaxDepth = 64;               // ray-tree depth (--max-depth, max_depth)
constexpr int kMaxAdaptiveDepth = 8;        // --adaptive-depth (256^2 lattice points per pixel)
constexpr std::uint64_t kMaxHeightFieldPoints = 4097ull * 4097ull;  // = the fractal's 12 levels
constexpr std::size_t kMaxBenchCases = std::size_t(1) << 20;       // pairs per benchmark case set
constexpr int kMaxBenchReps = 10000;
constexpr double kMaxBenchRepMs = 10000;  // one repetition at most 10 s (signals are polled between)

}  // namespace isect::io
