// `glassgen ARGS` in this process (RunCommand, app/cli.h), for tests that
// link the pipeline: the entry point is re-entrant and answers as a fresh
// process would. Header-only, so tests/support itself links no glassgen code.
#pragma once
#include <unistd.h>

#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "app/cli.h"
#include "support/process.h"

namespace glassgen_test {

// RunCommand with `cwd` as the working directory (relative --out, and the
// command line in file headers, are then a subprocess's).
inline RunResult RunInProcess(const std::vector<std::string>& args, const std::string& cwd) {
  char old[4096];
  EXPECT_NE(getcwd(old, sizeof old), nullptr);
  EXPECT_EQ(chdir(cwd.c_str()), 0);
  std::ostringstream out, err;
  RunResult r;
  r.code = glassgen::RunCommand(args, out, err);
  r.out = out.str(), r.err = err.str();
  EXPECT_EQ(chdir(old), 0);
  return r;
}

}  // namespace glassgen_test
