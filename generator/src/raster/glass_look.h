// The glass look of the image layers (raster/layers.h): the turbulence,
// the clear-glass mix it gives, and a run of texels in one cell shaded with
// it into the filter and colour layers. Internal to raster/layers.cpp (a
// header of its own only to keep that file readable).
#pragma once
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

#include "color/colors.h"
#include "color/palette.h"
#include "raster/layers.h"
#include "util/parallel.h"

namespace glassgen {
namespace detail {

// Linear [0, 1] to sRGB byte through a table (4096 steps; <= 0.5 byte off).
struct SrgbLut {
  uint8_t t[4097];
  SrgbLut() {
    for (int k = 0; k <= 4096; ++k) t[k] = static_cast<uint8_t>(std::lround(LinearToSrgb(k / 4096.0) * 255));
  }
  static int Index(double c) { return static_cast<int>(std::clamp(c, 0.0, 1.0) * 4096 + 0.5); }
  uint8_t operator()(double c) const { return t[Index(c)]; }
};

// Texels [0, n) of a run in one cell (colour lin, density rho0), mix[i] the
// glass mix of each (null: no glass look): their density and sRGB bytes.
// The same arithmetic as a texel at a time (ApplyGlassMix, then the table),
// in loops over the run that vectorise, the table lookups apart.
inline void ShadeRun(const std::array<double, 3>& lin, double rho0, const double* __restrict mix, int n,
                     float* __restrict filter, uint8_t* __restrict rgb, const SrgbLut& lut) {
  if (!mix) {
    const uint8_t px[3] = {lut(lin[0]), lut(lin[1]), lut(lin[2])};
    for (int i = 0; i < n; ++i) filter[i] = static_cast<float>(rho0), std::memcpy(rgb + 3 * i, px, 3);
    return;
  }
  constexpr int kChunk = 256;
  int idx[3][kChunk];
  for (int i0 = 0; i0 < n; i0 += kChunk) {
    const int m = std::min(kChunk, n - i0);
    const double* mm = mix + i0;
    for (int i = 0; i < m; ++i) filter[i0 + i] = static_cast<float>(rho0 * (1 - mm[i]));
    for (int k = 0; k < 3; ++k) {
      const double col = lin[static_cast<size_t>(k)];
      for (int i = 0; i < m; ++i) idx[k][i] = SrgbLut::Index(col + 0.5 * mm[i] * (1 - col));
    }
    uint8_t* out = rgb + 3 * static_cast<size_t>(i0);
    for (int i = 0; i < m; ++i)
      out[3 * i] = lut.t[idx[0][i]], out[3 * i + 1] = lut.t[idx[1][i]], out[3 * i + 2] = lut.t[idx[2][i]];
  }
}

// Glass-look turbulence: each octave's |noise| on its own grid, points a
// fifth of its wavelength apart (at least one texel), bilinearly interpolated.
class Turbulence {
 public:
  // W x H texels of sx x sy mm over a window Hmm tall.
  Turbulence(const GlassLook& look, int W, int H, double sx, double sy, double Hmm, int threads) {
    double amp = 1, norm = 0, f = 1 / look.scale;
    for (int oc = 0; oc < look.octaves; ++oc) norm += std::ldexp(1.0, -oc);
    for (int oc = 0; oc < look.octaves; ++oc, amp *= 0.5, f *= 2) {
      OctaveGrid g;
      const double wavelength_px = 1 / f / std::max(sx, sy);
      g.step = std::max(1, static_cast<int>(wavelength_px / 5));
      g.gw = (W - 1) / g.step + 2, g.gh = (H - 1) / g.step + 2;
      g.weight = 2 * amp / norm;  // |noise| has mean ~0.25: an even mix (0.5) is typical
      g.v.resize(static_cast<size_t>(g.gw) * g.gh);
      const uint64_t key = look.seed + static_cast<uint64_t>(oc) * 0x9E3779B97F4A7C15ull;
      ParallelFor(g.gh, threads, [&](int64_t j) {
        for (int i = 0; i < g.gw; ++i) {
          const double X = (i * g.step + 0.5) * sx * f, Y = (Hmm - (static_cast<double>(j) * g.step + 0.5) * sy) * f;
          const double fx = std::floor(X), fy = std::floor(Y);
          g.v[static_cast<size_t>(j) * g.gw + i] = static_cast<float>(
              std::fabs(GradientNoise(static_cast<int64_t>(fx), static_cast<int64_t>(fy), X - fx, Y - fy, key)));
        }
      });
      octaves_.push_back(std::move(g));
      cols_.push_back(MakeAxis(W, octaves_.back().step));
      rows_.push_back(MakeAxis(H, octaves_.back().step));
    }
  }

  // T[c] in [0, 1] for every texel c of row r (W of them). Each octave's
  // grid cell spans `step` columns: its four corners are loaded once and the
  // columns under it run in a loop the compiler vectorises. The arithmetic
  // per texel is the same expression in the same octave order as a texel at
  // a time (same doubles).
  void Row(int r, int W, double* __restrict T) const {
    std::fill(T, T + W, 0.0);
    for (size_t k = 0; k < octaves_.size(); ++k) {
      const OctaveGrid& g = octaves_[k];
      const int gj = rows_[k].cell[static_cast<size_t>(r)];
      const double fy = rows_[k].frac[static_cast<size_t>(r)], w = g.weight;
      const float* __restrict v0 = &g.v[static_cast<size_t>(gj) * g.gw];
      const float* __restrict v1 = v0 + g.gw;
      const double* __restrict fxs = cols_[k].frac.data();
      if (g.step == 1) {  // a grid point per texel (coarse maps): one loop over the row
        for (int c = 0; c < W; ++c) {
          const double fx = fxs[c];
          T[c] += w * ((1 - fy) * ((1 - fx) * v0[c] + fx * v0[c + 1]) + fy * ((1 - fx) * v1[c] + fx * v1[c + 1]));
        }
        continue;
      }
      for (int c0 = 0, gi = 0; c0 < W; c0 += g.step, ++gi) {
        const double t00 = v0[gi], t01 = v0[gi + 1], t10 = v1[gi], t11 = v1[gi + 1];
        const int c1 = std::min(W, c0 + g.step);
        for (int c = c0; c < c1; ++c) {
          const double fx = fxs[c];
          T[c] += w * ((1 - fy) * ((1 - fx) * t00 + fx * t01) + fy * ((1 - fx) * t10 + fx * t11));
        }
      }
    }
    for (int c = 0; c < W; ++c) T[c] = std::min(1.0, T[c]);
  }

 private:
  struct OctaveGrid { int step = 1, gw = 0, gh = 0; double weight = 0; std::vector<float> v; };
  // Grid cell and fraction of every column (or row) per octave, computed once
  // (the same expressions as per texel, so the same doubles): the divisions
  // were most of the per-texel cost.
  struct Axis { std::vector<int> cell; std::vector<double> frac; };
  static Axis MakeAxis(int n, int step) {
    Axis a;
    a.cell.resize(static_cast<size_t>(n));
    a.frac.resize(static_cast<size_t>(n));
    for (int c = 0; c < n; ++c) {
      a.cell[static_cast<size_t>(c)] = c / step;
      a.frac[static_cast<size_t>(c)] = static_cast<double>(c - (c / step) * step) / step;
    }
    return a;
  }
  std::vector<OctaveGrid> octaves_;
  std::vector<Axis> cols_, rows_;
};

// The glass look at turbulence T on a texel's linear colour and density.
// GlassMix: the share of clear glass at turbulence T; ApplyGlassMix: that
// share on a texel's linear colour and density.
inline double GlassMix(const GlassLook& look, double T) {
  const double m = look.amount * T, half = 0.5 * look.amount;
  const double w = look.clouding * (2 * T - 1) * (2 * T - 1);
  // Composite with clear (white) glass, then pull extremes toward the even mix.
  return (1 - w) * m + w * half;
}
inline void ApplyGlassMix(double mm, double col[3], double& rho) {
  // The filter layer blends toward clear glass in POV-Ray as well, so
  // the colour takes half the mix (whole would whiten twice).
  for (int k = 0; k < 3; ++k) col[k] = col[k] + 0.5 * mm * (1 - col[k]);
  rho *= 1 - mm;
}

}  // namespace detail
}  // namespace glassgen
