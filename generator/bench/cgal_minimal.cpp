// cgal_minimal: the anchor of `make bench`. The least work that
// gives the Voronoi cells of glassgen's sites with CGAL: CGAL 5.5
// Delaunay_triangulation_2 (Epick) of the same jittered sites (cells/lattice.h:
// same hash, same 2^-48 quantisation, seed 1, jitter 1, origin 0) by range
// insert, then the circumcentre of every finite face around each vertex.
// Nothing else: no clipping, no output arrays, no Layout.
//
//   cgal_minimal --cells N [--jitter J] [--seed S]
// prints one CSV line: sites,vertices,circumcentres,checksum,cpu_seconds
// (cpu_seconds: process CPU time of triangulation + circumcentres). The
// checksum (sum of circumcentre coordinates) keeps the work observable.
// Links CGAL and nothing of glassgen but the header-only lattice.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <string>
#include <vector>

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include "cells/lattice.h"

namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using DT = CGAL::Delaunay_triangulation_2<K>;

double CpuSeconds() {
  timespec ts;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

int Usage() {
  std::fprintf(stderr, "usage: cgal_minimal --cells N [--jitter J] [--seed S]\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  double cells = 1e6;
  glassgen::Lattice lat;
  lat.jitter = 1;
  lat.seed = 1;
  for (int k = 1; k + 1 < argc; k += 2) {
    const std::string a = argv[k];
    if (a == "--cells") cells = std::atof(argv[k + 1]);
    else if (a == "--jitter") lat.jitter = std::atof(argv[k + 1]);
    else if (a == "--seed") lat.seed = std::strtoull(argv[k + 1], nullptr, 10);
    else return Usage();
  }
  if (argc % 2 == 0 || !(cells >= 1)) return Usage();
  // The same square of lattice cells as glassgen's `--size SxS --cell 50`
  // with S = round(sqrt(N)) * 50.
  const long side = std::lround(std::sqrt(cells));
  const double t0 = CpuSeconds();
  std::vector<K::Point_2> pts;
  pts.reserve(static_cast<size_t>(side * side));
  for (long j = 0; j < side; ++j)
    for (long i = 0; i < side; ++i) {
      const glassgen::Vec2 s = lat.Site(i, j);
      pts.emplace_back(s.x, s.y);
    }
  DT dt(pts.begin(), pts.end());
  long long centres = 0;
  double checksum = 0;
  for (auto v = dt.finite_vertices_begin(); v != dt.finite_vertices_end(); ++v) {
    auto f = dt.incident_faces(v), done = f;
    do {
      if (!dt.is_infinite(f)) {
        const K::Point_2 c = dt.dual(f);
        checksum += c.x() + c.y();
        ++centres;
      }
    } while (++f != done);
  }
  const double cpu = CpuSeconds() - t0;
  std::printf("%zu,%zu,%lld,%.17g,%.6f\n", pts.size(), dt.number_of_vertices(), centres, checksum, cpu);
  return 0;
}
