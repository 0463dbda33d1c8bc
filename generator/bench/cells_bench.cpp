// cells_bench: glassgen's exact cells against CGAL (Delaunay of the same
// sites + dual + clip), and the "fast but wrong" 3x3-neighbour variant.
//
// Contract: for each size N (cells) a square rect window of sqrt(N) x sqrt(N)
// lattice cells (50 mm, jitter 1, seed 1) is computed by
//   glassgen exact   (NeighborSearch::Exact)        on 1 and 2 threads,
//   glassgen 3x3     (NeighborSearch::ThreeByThree) on 1 and 2 threads,
//   CGAL             (ComputeCellsCgal, sequential),
// each timed as the best of --reps runs (one run when a run takes > 4 s),
// wall time and process CPU time.
// Exact and CGAL cells are compared by lattice index: cell sets and
// neighbour sets must be identical ("agree"). The 3x3 variant's error is
// reported two ways at full jitter:
//   - cells: area its (too large, overlapping) cells claim beyond the exact
//     cells, as a share of the window area, and the share of cells that differ;
//   - texels: a texel grid over --texel-cells^2 lattice cells with
//     --texels-per-cell^2 texels each; the texel's cell by nearest site over
//     the 3x3 block of its lattice cell vs the exact nearest site (5x5 block,
//     which contains every possible nearest site); share that differ.
// Writes CSV files into --out (cells.csv, threebythree.csv) and prints them.
// Timings only; it asserts nothing but agreement (exit 1 on disagreement).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <fstream>
#include <map>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "cells/cells.h"
#include "geom/outline.h"
#include "cells/verify.h"

namespace glassgen {
namespace detail {

using Clock = std::chrono::steady_clock;

double Seconds(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }

struct Args {
  std::vector<double> sizes = {1e4, 1e5, 1e6};
  int reps = 3;
  int texel_cells = 600;     // lattice cells per side of the texel test
  int texels_per_cell = 8;   // texels per lattice cell per side
  std::string out = ".";
};

Lattice BenchLattice() {
  Lattice l;
  l.cell_w = l.cell_h = 50;
  l.jitter = 1;
  l.seed = 1;
  return l;
}

Outline BenchOutline(double n) {
  const double side = std::round(std::sqrt(n)) * 50;
  return MakeOutline(OutlineKind::Rect, side, side, 0.1);
}

double CpuSeconds() {
  timespec ts;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// Best-of-reps wall and process CPU time of fn(); fewer reps when one run is
// long. On a shared machine CPU time of a 1-thread run is the robust figure.
struct Timing { double wall = INFINITY, cpu = INFINITY; };
template <class F>
Timing TimeBest(int reps, F&& fn) {
  Timing best;
  for (int r = 0; r < reps; ++r) {
    auto t0 = Clock::now();
    double c0 = CpuSeconds();
    fn();
    double c = CpuSeconds() - c0;
    double s = Seconds(t0, Clock::now());
    best.wall = std::min(best.wall, s);
    best.cpu = std::min(best.cpu, c);
    if (s > 4) break;
  }
  return best;
}

// Cells and neighbour sets keyed by lattice index.
struct AgreeResult {
  size_t cells_a = 0, cells_b = 0, missing = 0, neighbor_mismatch = 0;
  bool Ok() const { return cells_a == cells_b && missing == 0 && neighbor_mismatch == 0; }
};

AgreeResult Compare(const Layout& a, const std::vector<ReferenceCell>& b) {
  AgreeResult r;
  const Subdivision& sa = a.subdivision;
  r.cells_a = sa.sites.size();
  r.cells_b = b.size();
  using Key = std::pair<int64_t, int64_t>;
  std::map<Key, size_t> idx;
  for (size_t k = 0; k < b.size(); ++k) idx[{b[k].index.i, b[k].index.j}] = k;
  for (CellView c : sa.cells()) {
    auto it = idx.find({c.index().i, c.index().j});
    if (it == idx.end()) {
      ++r.missing;
      continue;
    }
    std::set<Key> na, nb;
    for (int n : c.Neighbors()) na.insert({sa.index[static_cast<size_t>(n)].i, sa.index[static_cast<size_t>(n)].j});
    for (int n : b[it->second].neighbors) nb.insert({b[static_cast<size_t>(n)].index.i, b[static_cast<size_t>(n)].index.j});
    if (na != nb) ++r.neighbor_mismatch;
  }
  return r;
}

// The 3x3 variant's cells against the exact ones (same lattice indices).
struct CellError {
  double overlap_share = 0;  // (sum of 3x3 areas - sum of exact areas) / window area
  double cells_differ = 0;   // share of cells whose polygon differs
};

CellError CompareThreeByThree(const Layout& exact, const Layout& three) {
  CellError e;
  double sum_e = 0, sum_t = 0;
  for (CellView c : exact.subdivision.cells()) sum_e += c.area();
  for (CellView c : three.subdivision.cells()) sum_t += c.area();
  e.overlap_share = (sum_t - sum_e) / exact.outline.Area();
  using Key = std::pair<int64_t, int64_t>;
  std::map<Key, int> idx;
  for (CellView c : exact.subdivision.cells()) idx[{c.index().i, c.index().j}] = c.id();
  size_t differ = 0;
  for (CellView c : three.subdivision.cells()) {
    auto it = idx.find({c.index().i, c.index().j});
    if (it == idx.end() || exact.subdivision.cell(it->second).size() != c.size() ||
        std::fabs(exact.subdivision.cell(it->second).area() - c.area()) > 1e-9 * (1 + c.area()))
      ++differ;
  }
  e.cells_differ = static_cast<double>(differ) / static_cast<double>(three.subdivision.sites.size());
  return e;
}

// Texel test: nearest site over the 3x3 block vs over the 5x5 block.
struct TexelResult {
  long long texels = 0, wrong = 0;
  double ns_exact = 0, ns_three = 0;  // per texel, 1 thread
};

TexelResult TexelTest(int cells, int per_cell) {
  const Lattice lat = BenchLattice();
  const int m = 3, n = cells + 2 * m;
  std::vector<Vec2> sites(static_cast<size_t>(n) * n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) sites[static_cast<size_t>(j) * n + i] = lat.Site(i - m, j - m);
  auto site = [&](int i, int j) { return sites[static_cast<size_t>(j + m) * n + (i + m)]; };
  auto nearest = [&](double x, double y, int ci, int cj, int reach) {
    double best = INFINITY;
    int bi = 0, bj = 0;
    for (int dj = -reach; dj <= reach; ++dj)
      for (int di = -reach; di <= reach; ++di) {
        Vec2 s = site(ci + di, cj + dj);
        double d = (s.x - x) * (s.x - x) + (s.y - y) * (s.y - y);
        if (d < best) best = d, bi = ci + di, bj = cj + dj;
      }
    return static_cast<long long>(bj) * 1000003 + bi;
  };
  const long long side = static_cast<long long>(cells) * per_cell;
  const double step = 1.0 / per_cell;
  TexelResult r;
  r.texels = side * side;
  // Owners by both searches, row by row (timed separately, one thread).
  std::vector<long long> row_exact(static_cast<size_t>(side)), row_three(static_cast<size_t>(side));
  double t_exact = 0, t_three = 0;
  for (long long ty = 0; ty < side; ++ty) {
    const double y = (static_cast<double>(ty) + 0.5) * step;
    const int cj = static_cast<int>(ty / per_cell);
    auto t0 = Clock::now();
    for (long long tx = 0; tx < side; ++tx)
      row_three[static_cast<size_t>(tx)] =
          nearest((static_cast<double>(tx) + 0.5) * step, y, static_cast<int>(tx / per_cell), cj, 1);
    auto t1 = Clock::now();
    for (long long tx = 0; tx < side; ++tx)
      row_exact[static_cast<size_t>(tx)] =
          nearest((static_cast<double>(tx) + 0.5) * step, y, static_cast<int>(tx / per_cell), cj, 2);
    auto t2 = Clock::now();
    t_three += Seconds(t0, t1);
    t_exact += Seconds(t1, t2);
    for (long long tx = 0; tx < side; ++tx) r.wrong += row_three[static_cast<size_t>(tx)] != row_exact[static_cast<size_t>(tx)];
  }
  r.ns_exact = t_exact * 1e9 / static_cast<double>(r.texels);
  r.ns_three = t_three * 1e9 / static_cast<double>(r.texels);
  return r;
}

std::vector<double> ParseSizes(const char* s) {
  std::vector<double> out;
  std::string str(s);
  size_t p = 0;
  while (p <= str.size()) {
    size_t q = str.find(',', p);
    if (q == std::string::npos) q = str.size();
    if (q > p) out.push_back(std::atof(str.substr(p, q - p).c_str()));
    p = q + 1;
  }
  return out;
}

int Run(int argc, char** argv) {
  Args a;
  for (int k = 1; k < argc; ++k) {
    std::string s = argv[k];
    auto next = [&]() -> const char* {
      if (k + 1 >= argc) {
        std::fprintf(stderr, "glassgen: cells_bench: %s: missing value\n", s.c_str());
        std::exit(2);
      }
      return argv[++k];
    };
    if (s == "--sizes") a.sizes = ParseSizes(next());
    else if (s == "--reps") a.reps = std::atoi(next());
    else if (s == "--texel-cells") a.texel_cells = std::atoi(next());
    else if (s == "--texels-per-cell") a.texels_per_cell = std::atoi(next());
    else if (s == "--out") a.out = next();
    else {
      std::fprintf(stderr,
                   "usage: cells_bench [--sizes 1e4,1e5,...] [--reps N] [--texel-cells N] "
                   "[--texels-per-cell N] [--out DIR]\n");
      return 2;
    }
  }
  const Lattice lat = BenchLattice();
  bool all_agree = true;
  std::string cells_csv = "target,cells,method,threads,seconds,cells_per_s,cpu_seconds,agree\n";
  std::string three_csv = "target,cells,overlap_area_share,cells_differ_share\n";
  for (double n : a.sizes) {
    const Outline outline = BenchOutline(n);
    char line[256];
    // glassgen exact; the 1-thread result is kept for the comparisons.
    Layout exact;
    for (int threads : {1, 2}) {
      Layout keep;
      Timing s = TimeBest(a.reps, [&] { keep = ComputeCells(outline, lat, CellOptions{threads, NeighborSearch::Exact}); });
      std::snprintf(line, sizeof line, "%.0f,%zu,glassgen,%d,%.6f,%.6g,%.6f,\n", n, keep.subdivision.sites.size(), threads, s.wall,
                    static_cast<double>(keep.subdivision.sites.size()) / s.wall, s.cpu);
      cells_csv += line;
      std::fputs(line, stdout);
      std::fflush(stdout);
      if (threads == 1) exact = std::move(keep);
    }
    // 3x3 variant, up to 1e6 cells: its neighbours are not mutual, and at
    // 1e7 the grid subdivision's owner rule (which needs them mutual) meets
    // a vertex no cell owns and stops with an internal error.
    for (int threads : {1, 2}) {
      if (n > 1e6) break;
      Layout three;
      Timing s = TimeBest(a.reps, [&] {
        three = ComputeCells(outline, lat, CellOptions{threads, NeighborSearch::ThreeByThree});
      });
      std::snprintf(line, sizeof line, "%.0f,%zu,glassgen-3x3,%d,%.6f,%.6g,%.6f,\n", n, three.subdivision.sites.size(), threads,
                    s.wall, static_cast<double>(three.subdivision.sites.size()) / s.wall, s.cpu);
      cells_csv += line;
      std::fputs(line, stdout);
      if (threads == 1) {
        CellError e = CompareThreeByThree(exact, three);
        std::snprintf(line, sizeof line, "%.0f,%zu,%.6g,%.6g\n", n, three.subdivision.sites.size(), e.overlap_share, e.cells_differ);
        three_csv += line;
      }
    }
    // CGAL.
    {
      std::vector<ReferenceCell> cgal;
      Timing s = TimeBest(a.reps, [&] { cgal = ComputeCellsCgal(outline, lat); });
      AgreeResult ag = Compare(exact, cgal);
      all_agree = all_agree && ag.Ok();
      std::snprintf(line, sizeof line, "%.0f,%zu,cgal,1,%.6f,%.6g,%.6f,%s\n", n, cgal.size(), s.wall,
                    static_cast<double>(cgal.size()) / s.wall, s.cpu, ag.Ok() ? "yes" : "NO");
      cells_csv += line;
      std::fputs(line, stdout);
      if (!ag.Ok())
        std::fprintf(stderr, "glassgen: cells_bench: %.0f cells: CGAL disagrees: %zu vs %zu cells, %zu missing, %zu neighbour sets differ\n",
                     n, ag.cells_a, ag.cells_b, ag.missing, ag.neighbor_mismatch);
    }
    std::fflush(stdout);
  }
  std::fputs(three_csv.c_str(), stdout);
  TexelResult tr = TexelTest(a.texel_cells, a.texels_per_cell);
  char line[256];
  std::snprintf(line, sizeof line, "texels,wrong,share,ns_per_texel_5x5,ns_per_texel_3x3\n%lld,%lld,%.6g,%.4g,%.4g\n",
                tr.texels, tr.wrong, static_cast<double>(tr.wrong) / static_cast<double>(tr.texels), tr.ns_exact,
                tr.ns_three);
  std::fputs(line, stdout);
  auto write = [&](const std::string& name, const std::string& text) {
    std::ofstream f(a.out + "/" + name);
    f << text;
    if (!f) {
      std::fprintf(stderr, "glassgen: cells_bench: %s/%s: cannot write\n", a.out.c_str(), name.c_str());
      std::exit(3);
    }
  };
  write("cells.csv", cells_csv);
  write("threebythree.csv", three_csv);
  write("texels.csv", line);
  return all_agree ? 0 : 1;
}

}  // namespace detail
}  // namespace glassgen

int main(int argc, char** argv) { return glassgen::detail::Run(argc, argv); }
