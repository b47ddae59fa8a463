// isect/fuzz/outdir.hpp — a campaign's (or a merge's) output directory, owned by one run.
//
// The run holds an exclusive lock on DIR/campaign.lock (fcntl, also over NFS) for its whole life:
// a second run into DIR fails at once. DIR must be empty (a stale lock file aside) unless the run
// is told to replace an earlier campaign there (only files a campaign writes are removed; any
// other file is refused) or to resume it. Files are written beside their names and renamed; while
// a commit is under way (or, with --all-findings, while rows are appended) DIR/INCOMPLETE says so,
// and a directory with that marker is refused by merge, table and resume.
#pragma once

#include <string>
#include <vector>

namespace isect::fuzz {

enum class OutMode { fresh, replace, resume };

constexpr const char* kLockFile = "campaign.lock";
constexpr const char* kIncompleteFile = "INCOMPLETE";

class OutputDir {
 public:
  // Creates DIR if needed, takes the lock and checks what DIR holds against the mode; throws
  // std::invalid_argument with the reason (locked by another run, not empty, foreign files).
  OutputDir(const std::string& dir, OutMode mode, const std::string& what);
  ~OutputDir();
  OutputDir(const OutputDir&) = delete;
  OutputDir& operator=(const OutputDir&) = delete;

  const std::string& path() const { return dir_; }
  // DIR/INCOMPLETE with a line on why (written and flushed before the files it covers change).
  void mark_incomplete(const std::string& why);
  void clear_incomplete();

 private:
  std::string dir_;
  int lock_fd_ = -1;
};

// Throws std::invalid_argument when DIR holds the INCOMPLETE marker (a run is in progress, or
// was killed while it wrote its files).
void require_complete_dir(const std::string& dir);

// The names a campaign writes (summary.csv, summary.md, campaign.json, findings/, the lock and
// the marker); anything else in DIR is foreign.
bool is_campaign_file(const std::string& name);

}  // namespace isect::fuzz
