// tests/child_process.hpp — for tests that start `isect` in a child process and signal it: start
// it, wait until it catches the signal (so the signal reaches its handler and not the default
// action of a process still loading: on a busy machine `isect` takes seconds to start), signal it
// and wait for its exit.
#pragma once

#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstdio>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>
#include <thread>

#include <catch2/catch.hpp>

// Polls /proc/PID for up to 60 s: the process runs `isect` (exec'ed: the forked test process has
// the test framework's handlers until then) and SigCgt has the signal.
inline void wait_for_handler(pid_t pid, int sig) {
  const std::string proc = "/proc/" + std::to_string(pid);
  for (int i = 0; i < 3000; ++i) {
    std::error_code ec;
    const std::filesystem::path exe = std::filesystem::read_symlink(proc + "/exe", ec);
    if (ec || exe.filename() != "isect") {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      continue;
    }
    std::ifstream st(proc + "/status");
    std::string line;
    while (std::getline(st, line))
      if (line.rfind("SigCgt:", 0) == 0 && (std::stoull(line.substr(7), nullptr, 16) >> (sig - 1)) & 1) return;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  FAIL("process " << pid << " never installed a handler for signal " << sig);
}

// Starts `BIN ARGS...` in a child with stderr (and stdout, when asked) sent to /dev/null.
inline pid_t spawn(const std::string& bin, const std::vector<std::string>& args, bool mute_stdout = false) {
  std::vector<std::string> all = {bin};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& x : all) argv.push_back(x.data());
  argv.push_back(nullptr);
  const pid_t pid = ::fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    std::freopen("/dev/null", "w", stderr);
    if (mute_stdout) std::freopen("/dev/null", "w", stdout);
    ::execv(bin.c_str(), argv.data());
    ::_exit(127);
  }
  return pid;
}

struct Stopped {
  int status = 0;                                // as waitpid gives it
  std::chrono::steady_clock::duration after{};  // from the signal to the exit
};
// Once the child handles `sig`, lets it run for `run_for`, sends `sig` and waits for its exit.
inline Stopped stop_after(pid_t pid, int sig, std::chrono::milliseconds run_for) {
  wait_for_handler(pid, sig);
  std::this_thread::sleep_for(run_for);
  REQUIRE(::kill(pid, sig) == 0);
  const auto t0 = std::chrono::steady_clock::now();
  Stopped s;
  REQUIRE(::waitpid(pid, &s.status, 0) == pid);
  s.after = std::chrono::steady_clock::now() - t0;
  return s;
}
