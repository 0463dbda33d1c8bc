// fast_cells_bench: the row kernel alone (cells/fast_cells.h), per SIMD
// target this CPU runs: site hashing and topology of N = side^2 cells, cells
// per second of thread CPU time, and how many cells took the exact path.
//   fast_cells_bench [--cells N]     prints target,cells,hash_s,kernel_s,fallback
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>

#include "cells/fast_cells.h"
#include "hwy/targets.h"

namespace {
double Cpu() {
  timespec t;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}
}  // namespace

int main(int argc, char** argv) {
  double cells = 1e6;
  if (argc == 3 && std::string(argv[1]) == "--cells") cells = std::atof(argv[2]);
  const int64_t side = std::llround(std::sqrt(cells));
  glassgen::Lattice l;
  const double t0 = Cpu();
  glassgen::SiteGrid grid(l, 0, side, 0, side);
  for (int64_t r = 0; r < grid.rows(); ++r) grid.FillRow(r);
  const double hash_s = Cpu() - t0;
  glassgen::RowCells rc;
  rc.with_vertices = false;  // what ComputeCells asks for: the topology
  std::printf("target,cells,hash_s,kernel_s,fallback\n");
  const int64_t targets = hwy::SupportedTargets() & HWY_TARGETS;
  for (int64_t t = targets; t != 0; t &= t - 1) {
    hwy::SetSupportedTargetsForTest(t & -t);
    size_t fallback = 0;
    const double k0 = Cpu();
    for (int64_t j = 0; j < side; ++j) {
      glassgen::ComputeRowCells(grid.Row(j), side, rc);
      fallback += rc.fallback_cells;
    }
    std::printf("%s,%lld,%.4f,%.4f,%zu\n", glassgen::FastCellsTarget(), static_cast<long long>(side * side), hash_s,
                Cpu() - k0, fallback);
  }
  hwy::SetSupportedTargetsForTest(0);
  return 0;
}
