// The command line: `glassgen window` and `glassgen verify`.
//
// RunCommand is the whole command in-process: it owns everything it parses,
// so it can be called any number of times with any arguments and answers as
// a fresh process would (exit code, stdout, stderr, files).
#pragma once
#include <iosfwd>
#include <string>
#include <vector>

#include "app/options.h"
#include "util/output_set.h"

namespace glassgen {

// `args` without the program name; returns the exit code (README: Exit codes).
// With `memory`, `glassgen window` puts its files there by name instead of
// into --out (the studio's server; nothing is written to the user's folders).
int RunCommand(const std::vector<std::string>& args, std::ostream& out, std::ostream& err,
               FileBytes* memory = nullptr);

// main(): RunCommand on argv, std::cout and std::cerr.
int Main(int argc, char** argv);

namespace detail {

// The command line without running it: what `glassgen ARGS` would answer
// before computing anything (options, budgets, stage checks, the outline).
// Returns that exit code (0 when it would go on to compute); messages (one
// line each) are appended to `messages`; `parsed` receives the window
// options when the code is 0. For the option fuzzer and tests.
int DryRun(const std::vector<std::string>& args, std::string* messages, WindowOptions* parsed = nullptr);

}  // namespace detail
}  // namespace glassgen
