// Error tiers (pbrt-v4 style): bad user input and unwritable output are
// exceptions the command turns into messages and exit codes; bugs are CHECKs.
#pragma once
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>

namespace glassgen {

// Exit codes of the command, documented in README.md.
// 4: an internal error (a bug: please report it); outputs are still atomic.
enum class ExitCode : int { Ok = 0, VerifyMismatch = 1, BadInput = 2, OutputFailed = 3, Internal = 4 };

// Bad arguments or input files. `what` is "<flag or file>: <why>".
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};
// An output file or directory that cannot be written.
struct OutputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace glassgen

#define GLASSGEN_CHECK(cond)                                                        \
  do {                                                                              \
    if (!(cond)) {                                                                  \
      std::fprintf(stderr, "glassgen: internal error: %s:%d: CHECK(%s) failed\n",   \
                   __FILE__, __LINE__, #cond);                                      \
      std::abort();                                                                 \
    }                                                                               \
  } while (0)
