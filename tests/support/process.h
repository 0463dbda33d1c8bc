// Subprocesses for tests: run a program (glassgen, a script, POV-Ray) with a
// timeout and capture what it printed, or start one and signal it.
#pragma once
#include <sys/types.h>

#include <string>
#include <utility>
#include <vector>

namespace glassgen_test {

struct RunResult {
  int code = -1;          // exit status, or 128 + signal when killed (as a shell says)
  int signal = 0;         // the signal that ended it, or 0
  bool timed_out = false;
  std::string out, err;   // stdout, stderr (Shell: both in out)
};

struct RunOptions {
  RunOptions() = default;
  RunOptions(std::string dir, double timeout = 600) : cwd(std::move(dir)), timeout_s(timeout) {}  // NOLINT: {cwd, timeout}
  std::string cwd;                // working directory ("": the test's)
  double timeout_s = 600;         // then SIGKILL, and timed_out
  bool merge_stderr = false;      // stderr into out
  std::vector<std::string> env;   // "NAME=value" set for the child, over the test's own
};

// A started process; its output goes to files in a private folder (never
// in a folder the test snapshots), removed by Wait.
struct Child {
  pid_t pid = -1;
  std::string capture;
  bool merge_stderr = false;
};

// argv[0] is a path or a name looked up in PATH.
Child Spawn(const std::vector<std::string>& argv, const RunOptions& o = {});
RunResult Wait(Child& child, double timeout_s = 600);
RunResult Run(const std::vector<std::string>& argv, const RunOptions& o = {});
// bin/glassgen (GLASSGEN_BIN) with these arguments.
std::vector<std::string> GlassgenArgv(const std::vector<std::string>& args);
RunResult Glassgen(const std::vector<std::string>& args, const RunOptions& o = {});
// Every value of `glassgen window --formats` but "none", read from the
// binary's own message for an unknown one, so formats that later stages add
// are covered without editing a test.
std::vector<std::string> GlassgenFormats();

// `bash -c script`, stdout and stderr together in out.
RunResult Shell(const std::string& script, RunOptions o = {});
// Shell for every script, all at once; the results in the scripts' order.
// For independent POV-Ray renders: a small render is mostly POV-Ray
// waiting on its own timers (~0.8 s of wall time over its CPU time), so
// renders side by side cost the CPU of one after the other but not the wait.
std::vector<RunResult> ShellAll(const std::vector<std::string>& scripts, RunOptions o = {});

// "a  b c" -> {"a", "b", "c"}: an argument list written as one string
// (split at spaces only; no quoting).
std::vector<std::string> Words(const std::string& s);
// `s` single-quoted for a shell command line (any characters).
std::string Quote(const std::string& s);
// "glassgen 'a' 'b'": a command line for failure messages.
std::string Join(const std::vector<std::string>& args);

}  // namespace glassgen_test
