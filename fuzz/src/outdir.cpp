#include "isect/fuzz/outdir.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include "isect/files.hpp"

namespace isect::fuzz {
namespace fs = std::filesystem;

bool is_campaign_file(const std::string& name) {
  return name == "summary.csv" || name == "summary.md" || name == "campaign.json" || name == "findings" ||
         name == kLockFile || name == kIncompleteFile || (name.size() > 1 && name[0] == '.' && name.find(".tmp-") != std::string::npos);
}

namespace {

// Findings files are METHOD-f32.csv / METHOD-f64.csv (and our temporaries).
bool is_findings_file(const std::string& name) {
  if (name.size() > 1 && name[0] == '.' && name.find(".tmp-") != std::string::npos) return true;
  auto ends = [&](const char* s) { const std::size_t n = std::strlen(s); return name.size() > n && name.compare(name.size() - n, n, s) == 0; };
  return ends("-f32.csv") || ends("-f64.csv");
}

std::vector<std::string> foreign_files(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string n = e.path().filename().string();
    if (!is_campaign_file(n)) out.push_back(n);
    else if (n == "findings") {
      if (!e.is_directory()) out.push_back(n);
      else
        for (const auto& f : fs::directory_iterator(e.path()))
          if (!is_findings_file(f.path().filename().string())) out.push_back("findings/" + f.path().filename().string());
    }
  }
  return out;
}

bool holds_campaign(const fs::path& dir) {
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string n = e.path().filename().string();
    if (n != kLockFile) return true;
  }
  return false;
}

}  // namespace

OutputDir::OutputDir(const std::string& dir, OutMode mode, const std::string& what) : dir_(dir) {
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
    throw std::invalid_argument(what + " " + dir + ": exists and is not a directory");
  fs::create_directories(dir, ec);
  if (ec) throw std::invalid_argument(what + " " + dir + ": cannot create it: " + ec.message());
  const std::string lock = (fs::path(dir) / kLockFile).string();
  lock_fd_ = ::open(lock.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0666);
  if (lock_fd_ < 0) throw std::invalid_argument(what + " " + dir + ": cannot create " + kLockFile + ": " + io::errno_text(errno));
  struct flock fl {};
  fl.l_type = F_WRLCK;
  fl.l_whence = SEEK_SET;
  if (::fcntl(lock_fd_, F_OFD_SETLK, &fl) != 0) {
    const int e = errno;
    ::close(lock_fd_);
    lock_fd_ = -1;
    if (e == EAGAIN || e == EACCES)
      throw std::invalid_argument(what + " " + dir + ": another isect run is writing into it (it holds " + kLockFile +
                                  "); give each run its own directory");
    throw std::invalid_argument(what + " " + dir + ": cannot lock " + kLockFile + ": " + io::errno_text(e));
  }
  const auto foreign = foreign_files(dir);
  if (!foreign.empty())
    throw std::invalid_argument(what + " " + dir + ": holds files a campaign does not write (" + foreign[0] +
                                (foreign.size() > 1 ? " and " + std::to_string(foreign.size() - 1) + " more" : "") +
                                "); choose an empty directory");
  const bool marked = fs::exists(fs::path(dir) / kIncompleteFile);
  switch (mode) {
    case OutMode::fresh:
      if (holds_campaign(dir))
        throw std::invalid_argument(what + " " + dir + ": is not empty (an earlier campaign's files" +
                                    (marked ? ", marked INCOMPLETE" : "") +
                                    "); give --replace to overwrite it" + (marked ? "" : " or --resume to continue it"));
      break;
    case OutMode::replace:
      for (const auto& e : fs::directory_iterator(dir))
        if (e.path().filename() != kLockFile) fs::remove_all(e.path());
      break;
    case OutMode::resume:
      if (marked)
        throw std::invalid_argument(what + " " + dir + ": is marked INCOMPLETE (a run was killed while it wrote its "
                                    "files, or appended --all-findings rows): it cannot be resumed; use --replace");
      if (!fs::exists(fs::path(dir) / "campaign.json"))
        throw std::invalid_argument(what + " " + dir + ": has no campaign.json to resume");
      break;
  }
}

OutputDir::~OutputDir() {
  if (lock_fd_ >= 0) ::close(lock_fd_);  // releases the lock; the file stays (removing it would race)
}

void OutputDir::mark_incomplete(const std::string& why) {
  io::write_file_atomic((fs::path(dir_) / kIncompleteFile).string(),
                        "This directory is not a complete campaign record: " + why + "\n");
}

void OutputDir::clear_incomplete() {
  std::error_code ec;
  fs::remove(fs::path(dir_) / kIncompleteFile, ec);
  if (ec) throw io::FileError("cannot remove " + (fs::path(dir_) / kIncompleteFile).string() + ": " + ec.message());
}

void require_complete_dir(const std::string& dir) {
  if (fs::exists(fs::path(dir) / kIncompleteFile))
    throw std::invalid_argument(dir + ": is marked INCOMPLETE (a run is writing into it or was killed while it did)");
}

}  // namespace isect::fuzz
