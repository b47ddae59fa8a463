// Running the isect program as a user does, for the CLI tests: exit code, stdout, stderr.
#pragma once

#include <catch2/catch.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace isect::test {

struct Run {
  int code;
  std::string out, err;
};

// ctest runs the test cases of a file as parallel processes: every scratch file carries the pid,
// or one process reads another's stderr.
inline std::string scratch(const std::string& name) {
  return "/tmp/isect_cli_" + std::to_string(::getpid()) + "_" + name;
}

inline Run run(const std::string& args) {
  const std::string err_path = scratch("stderr.txt");
  const std::string cmd = std::string(ISECT_BIN_DIR) + "/isect " + args + " 2>" + err_path;
  FILE* p = popen(cmd.c_str(), "r");
  REQUIRE(p);
  std::string out;
  char buf[4096];
  for (std::size_t n; (n = fread(buf, 1, sizeof buf, p)) > 0;) out.append(buf, n);
  const int status = pclose(p);
  std::ifstream e(err_path);
  std::stringstream ss;
  ss << e.rdbuf();
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out, ss.str()};
}

inline std::vector<std::string> lines(const std::string& s) {
  std::vector<std::string> v;
  std::stringstream ss(s);
  for (std::string l; std::getline(ss, l);) v.push_back(l);
  return v;
}

inline std::string slurp(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

}  // namespace isect::test
