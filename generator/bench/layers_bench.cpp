// layers_bench: ns per texel of the image layers (layers.h), one thread, at
// 8, 32 and 128 texels per cell, against a per-texel 3x3 Worley search of
// the same sites (the shader way: nearest site over the 3 x 3 lattice cells
// around the texel, F2 - F1 threshold for the lead; not exact: at full
// jitter a nearer site can lie outside the 3 x 3 block, docs/cells.md).
//
//   IdLead        id + exact analytic lead coverage (no colour layers)
//   AllFlat       id, lead, filter, colour; flat glass (--glass-amount 0)
//   AllLook       all layers with the default glass look (turbulence, clouding)
//   AllLookPng    AllLook plus PNG encoding of the four layers (OpenImageIO)
//   Worley3x3     baseline: id + F2 - F1 lead per texel, sites precomputed
// Texels: 2048 x 2048 (QUICK=1 in the environment: 1024 x 1024), 1 texel per
// mm, cells of sqrt(T) mm. Counter s/texel = CPU time / texels (one thread).
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdlib>
#include <map>
#include <memory>
#include <string>
#include <unistd.h>

#include "cells/cells.h"
#include "color/colors.h"
#include "raster/layer_png.h"
#include "raster/layers.h"

namespace glassgen {
namespace {

int Side() {
  const char* q = std::getenv("QUICK");
  return q && *q && std::string(q) != "0" ? 1024 : 2048;
}

struct Fixture {
  Layout layout;
  CellColors colors;
  LayerSize size;
};

const Fixture& Get(int texels_per_cell) {
  static std::map<int, std::unique_ptr<Fixture>> cache;
  auto& f = cache[texels_per_cell];
  if (!f) {
    f = std::make_unique<Fixture>();
    const double side = Side(), cell = std::sqrt(static_cast<double>(texels_per_cell));
    Lattice l;
    l.cell_w = l.cell_h = cell, l.jitter = 1, l.seed = 1;
    f->layout = ComputeCells(MakeOutline(OutlineKind::Rect, side, side, 0.1), l, CellOptions{2});
    f->colors = ComputeColors(f->layout, ColorOptions{});
    f->size = ChooseLayerSize(side, side, 1.0, 0, 1e6);
  }
  return *f;
}

void SetCounters(benchmark::State& state, const Fixture& f) {
  const double texels = static_cast<double>(f.size.width) * f.size.height;
  // Seconds per texel of CPU time (one thread; robust on a shared machine),
  // printed with an SI prefix: "12.3n" is 12.3 ns per texel.
  state.counters["s/texel"] = benchmark::Counter(texels, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["cells"] = static_cast<double>(f.layout.subdivision.sites.size());
}

void RunLayers(benchmark::State& state, bool colour, double amount, bool png) {
  const Fixture& f = Get(static_cast<int>(state.range(0)));
  LayerOptions o;
  o.threads = 1;
  o.look.amount = amount;
  const std::string dir = "/tmp/layers_bench_" + std::to_string(getpid());
  if (png) std::system(("mkdir -p " + dir).c_str());
  for (auto _ : state) {
    Layers L = RasterizeLayers(f.layout, f.colors.colors, f.colors.densities, f.size, o, LayerMask{colour});
    if (png) {
      WriteColorPng(L, dir + "/c.png");
      WriteGreyPng(L, L.filter, dir + "/f.png");
      WriteGreyPng(L, L.lead, dir + "/l.png");
      WriteIdPng(L, dir + "/i.png");
    }
    benchmark::DoNotOptimize(L.id.data());
  }
  if (png) std::system(("rm -rf " + dir).c_str());
  SetCounters(state, f);
}

void BM_IdLead(benchmark::State& s) { RunLayers(s, false, 0, false); }
void BM_AllFlat(benchmark::State& s) { RunLayers(s, true, 0, false); }
void BM_AllLook(benchmark::State& s) { RunLayers(s, true, GlassLook{}.amount, false); }
void BM_AllLookPng(benchmark::State& s) { RunLayers(s, true, GlassLook{}.amount, true); }

// Baseline: per texel, nearest and second-nearest site over the 3 x 3
// lattice cells around it (sites precomputed), lead where F2 - F1 < came.
void BM_Worley3x3(benchmark::State& state) {
  const Fixture& f = Get(static_cast<int>(state.range(0)));
  const Lattice& l = f.layout.lattice;
  const int W = f.size.width, H = f.size.height;
  const int ni = static_cast<int>(std::ceil(W / l.cell_w)) + 2, nj = static_cast<int>(std::ceil(H / l.cell_h)) + 2;
  std::vector<Vec2> sites(static_cast<size_t>(ni) * nj);  // lattice (i - 1, j - 1), mm
  for (int j = 0; j < nj; ++j)
    for (int i = 0; i < ni; ++i) sites[static_cast<size_t>(j) * ni + i] = l.ToMm(l.Site(i - 1, j - 1));
  std::vector<int32_t> id(static_cast<size_t>(W) * H);
  std::vector<float> lead(id.size());
  const double half = 6.35 / 2;
  for (auto _ : state) {
    for (int r = 0; r < H; ++r) {
      const double y = H - (r + 0.5);
      const int cj = static_cast<int>(y / l.cell_h) + 1;
      for (int c = 0; c < W; ++c) {
        const double x = c + 0.5;
        const int ci = static_cast<int>(x / l.cell_w) + 1;
        double f1 = 1e300, f2 = 1e300;
        int best = -1;
        for (int dj = -1; dj <= 1; ++dj)
          for (int di = -1; di <= 1; ++di) {
            const int k = (cj + dj) * ni + ci + di;
            const double dx = sites[static_cast<size_t>(k)].x - x, dy = sites[static_cast<size_t>(k)].y - y;
            const double d = dx * dx + dy * dy;
            if (d < f1) f2 = f1, f1 = d, best = k;
            else if (d < f2) f2 = d;
          }
        const size_t t = static_cast<size_t>(r) * W + c;
        id[t] = best;
        const double e = std::sqrt(f2) - std::sqrt(f1);
        lead[t] = static_cast<float>(std::clamp(0.5 + (2 * half - e) * 0.5, 0.0, 1.0));
      }
    }
    benchmark::DoNotOptimize(id.data());
    benchmark::DoNotOptimize(lead.data());
  }
  SetCounters(state, f);
}

BENCHMARK(BM_IdLead)->Arg(8)->Arg(32)->Arg(128)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_AllFlat)->Arg(8)->Arg(32)->Arg(128)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_AllLook)->Arg(8)->Arg(32)->Arg(128)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_AllLookPng)->Arg(8)->Arg(32)->Arg(128)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Worley3x3)->Arg(8)->Arg(32)->Arg(128)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace glassgen

BENCHMARK_MAIN();
