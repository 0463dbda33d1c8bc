// libFuzzer target: see CheckCells in fuzz_checks.h for what must hold.
#include <cstdio>
#include <cstdlib>

#include "fuzz_checks.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::string problem = glassgen::fuzz::CheckCells(data, size);
  if (!problem.empty()) {
    std::fprintf(stderr, "fuzz_cells: %s\n", problem.c_str());
    std::abort();
  }
  return 0;
}
