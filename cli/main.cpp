// isect — the lab's one program. Subcommands live in cli/cmd_*.cpp and register themselves.
#include <algorithm>
#include <csignal>
#include <cstdio>
#include <new>

#if ISECT_HAVE_RENDER
#include <tbb/global_control.h>
#endif

#include "commands.hpp"

namespace {
int run(int argc, char** argv);
}

// The scheduler's worker threads are joined before the program exits (tbb::finalize), so that no
// worker is still ending while the exit runs: LeakSanitizer's exit-time check stops every thread,
// and a thread in the middle of ending can crash its tracer (the asan build's tests run isect).
int main(int argc, char** argv) {
#if ISECT_HAVE_RENDER
  tbb::task_scheduler_handle scheduler{tbb::attach{}};
  const int rc = run(argc, argv);
  (void)tbb::finalize(scheduler, std::nothrow);  // false (nothing joined) when a task arena is still alive
  return rc;
#else
  return run(argc, argv);
#endif
}

namespace {
int run(int argc, char** argv) {
  CLI::App app{"isect: a numerical-robustness and intersection test lab for ray tracing.\n"
               "Every routine against exact answers: methods, eval, explain, fuzz, table, bench, "
               "render, report.",
               "isect"};
  // A file-size limit (ulimit -f) is then a write error with its reason, not a kill by SIGXFSZ.
  std::signal(SIGXFSZ, SIG_IGN);
  app.require_subcommand(1);
  app.set_version_flag("--version", "isect 0.1.0");
  auto& table = isect::cli::command_table();
  std::sort(table.begin(), table.end(), [](auto& a, auto& b) { return a.order < b.order; });
  for (auto& c : table) c.add(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // CLI11 uses exit code 0 for --help and --version; every usage error is 2, on one line.
    if (e.get_exit_code() == 0) return app.exit(e);
    std::fprintf(stderr, "isect: %s (see --help)\n", e.what());
    return 2;
  } catch (const isect::cli::Exit& e) {
    if (e.what()[0]) std::fprintf(stderr, "isect: %s\n", e.what());
    return e.code;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "isect: error: out of memory: the input or the options asked for more memory than "
                         "this machine has\n");
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "isect: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
}  // namespace
