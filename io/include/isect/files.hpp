// isect/files.hpp — reading and writing files so that a bad path fails early with its reason
// (errno text), a special or oversized file is refused instead of read without end, and an
// output is either the complete new file or the previous one (written beside it, then renamed).
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>

namespace isect::io {

struct FileError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// "No such file or directory" and the like for the current errno (or the given one).
std::string errno_text(int err);

// The whole of a regular file of at most max_bytes. Throws FileError naming the path and the
// reason: cannot open (errno), a directory, not a regular file (a FIFO, /dev/zero), too large.
std::string read_text_file(const std::string& path, std::uint64_t max_bytes);

// Throws FileError unless `path` can be created or replaced as a file: its directory exists and is
// writable, and the path is not a directory. `what` names the option in the message.
void check_output_file(const std::string& path, const std::string& what);

// Writes text to path.tmp-PID in the same directory, flushes it to disk and renames it over path.
// On any failure the temporary is removed and FileError names the path and the reason; path then
// still holds what it held before.
void write_file_atomic(const std::string& path, const std::string& text);

// A temporary name beside `path` with the same extension (for writers that pick the format by it).
std::string temp_path_beside(const std::string& path);
// Renames tmp over path (fsyncs the directory); throws FileError.
void commit_temp(const std::string& tmp, const std::string& path);

}  // namespace isect::io
