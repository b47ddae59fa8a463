#include "isect/files.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

namespace isect::io {
namespace fs = std::filesystem;

std::string errno_text(int err) { return std::strerror(err); }

std::string read_text_file(const std::string& path, std::uint64_t max_bytes) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
  if (fd < 0) throw FileError(path + ": cannot open: " + errno_text(errno));
  struct stat st {};
  if (::fstat(fd, &st) != 0) {
    const int e = errno;
    ::close(fd);
    throw FileError(path + ": cannot read: " + errno_text(e));
  }
  if (S_ISDIR(st.st_mode)) {
    ::close(fd);
    throw FileError(path + ": is a directory, not a file");
  }
  if (!S_ISREG(st.st_mode)) {
    ::close(fd);
    throw FileError(path + ": not a regular file (a device, FIFO or socket is not read)");
  }
  if (std::uint64_t(st.st_size) > max_bytes) {
    ::close(fd);
    throw FileError(path + ": " + std::to_string(st.st_size) + " bytes, more than the limit of " +
                    std::to_string(max_bytes));
  }
  std::string text;
  text.resize(std::size_t(st.st_size));
  std::size_t got = 0;
  while (got < text.size()) {
    const ssize_t n = ::read(fd, text.data() + got, text.size() - got);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const int e = errno;
      ::close(fd);
      throw FileError(path + ": cannot read: " + errno_text(e));
    }
    if (n == 0) break;  // shrank while read
    got += std::size_t(n);
  }
  ::close(fd);
  text.resize(got);
  return text;
}

void check_output_file(const std::string& path, const std::string& what) {
  const std::string who = what.empty() ? path : what + " " + path;
  if (path.empty()) throw FileError(what + ": empty path");
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw FileError(who + ": is a directory, not a file");
  fs::path dir = fs::path(path).parent_path();
  if (dir.empty()) dir = ".";
  if (!fs::exists(dir, ec)) throw FileError(who + ": the directory " + dir.string() + " does not exist");
  if (!fs::is_directory(dir, ec)) throw FileError(who + ": " + dir.string() + " is not a directory");
  if (::access(dir.c_str(), W_OK | X_OK) != 0)
    throw FileError(who + ": cannot write in " + dir.string() + ": " + errno_text(errno));
  if (fs::exists(path, ec) && ::access(path.c_str(), W_OK) != 0)
    throw FileError(who + ": cannot replace it: " + errno_text(errno));
}

std::string temp_path_beside(const std::string& path) {
  const fs::path p(path);
  const std::string name = "." + p.stem().string() + ".tmp-" + std::to_string(::getpid()) + p.extension().string();
  return (p.parent_path() / name).string();
}

namespace {
void sync_dir_of(const std::string& path) {
  fs::path dir = fs::path(path).parent_path();
  if (dir.empty()) dir = ".";
  const int d = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (d >= 0) {
    ::fsync(d);
    ::close(d);
  }
}
}  // namespace

void commit_temp(const std::string& tmp, const std::string& path) {
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
    const int e = errno;
    ::unlink(tmp.c_str());
    throw FileError("cannot write " + path + ": " + errno_text(e));
  }
  sync_dir_of(path);
}

void write_file_atomic(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp-" + std::to_string(::getpid());
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd < 0) throw FileError("cannot write " + path + ": " + errno_text(errno));
  const char* p = text.data();
  std::size_t n = text.size();
  int err = 0;
  while (n > 0 && !err) {
    const ssize_t w = ::write(fd, p, n);
    if (w < 0) {
      if (errno != EINTR) err = errno;
      continue;
    }
    p += w;
    n -= std::size_t(w);
  }
  if (!err && ::fsync(fd) != 0) err = errno;
  if (::close(fd) != 0 && !err) err = errno;
  if (err) {
    ::unlink(tmp.c_str());
    throw FileError("cannot write " + path + ": " + errno_text(err));
  }
  commit_temp(tmp, path);
}

}  // namespace isect::io
