// tests/wait_for_handler.hpp — for tests that signal a program they started: wait until it
// catches the signal, so the signal reaches its handler and not the default action of a process
// still loading (on a busy machine `isect` takes seconds to start).
#pragma once

#include <sys/types.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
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
