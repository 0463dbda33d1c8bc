// The command line without running it: what `glassgen ARGS` would answer
// before computing anything. For the option fuzzer and tests; the command
// itself is Main (pipeline.h).
#pragma once
#include <string>
#include <vector>

#include "app/pipeline.h"

namespace glassgen {
namespace detail {

// Parses `args` (without the program name) and runs every check made
// before computing: options, budgets, stage checks, the outline. Returns the
// exit code the command would give at that point (0 when it would go on to
// compute); messages (one line each) are appended to `messages` instead of
// stderr; `parsed` receives the window options when the code is 0.
int DryRun(const std::vector<std::string>& args, std::string* messages, CoreOptions* parsed = nullptr);

}  // namespace detail
}  // namespace glassgen
