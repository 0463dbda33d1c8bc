// Jittered-grid sites. One site per lattice cell (i, j); in lattice units the
// site is (i + u, j + v) with u, v = 0.5 + jitter * (h - 0.5), h in [0, 1)
// from HashLattice(i, j, seed). u and v are rounded to multiples of 2^-48,
// so local coordinates (dx + u) for small integer dx are exact doubles and
// every cell's local frame is an exact integer translate of its neighbours'.
#pragma once
#include <cmath>
#include <cstdint>

#include "geom/geometry.h"
#include "util/hash.h"

namespace glassgen {

struct Lattice {
  double cell_w = 50, cell_h = 50;  // S x T, mm
  double jitter = 1;                // 0..1
  uint64_t seed = 1;
  int64_t origin_i = 0, origin_j = 0;  // lattice index of the window's lower-left corner

  // Offset of site (i, j) inside its lattice cell, each coordinate in [0, 1).
  // (i, j) are window-relative; the absolute index (origin + i) is hashed.
  Vec2 SiteOffset(int64_t i, int64_t j) const {
    auto h = HashLattice(origin_i + i, origin_j + j, seed, /*stream=*/0);
    return {Quantize(0.5 + jitter * (UnitFromBits(h[0]) - 0.5)),
            Quantize(0.5 + jitter * (UnitFromBits(h[1]) - 0.5))};
  }
  // Site in window-relative lattice units.
  Vec2 Site(int64_t i, int64_t j) const {
    Vec2 o = SiteOffset(i, j);
    return {static_cast<double>(i) + o.x, static_cast<double>(j) + o.y};
  }
  Vec2 ToMm(Vec2 lattice) const { return {lattice.x * cell_w, lattice.y * cell_h}; }
  Vec2 FromMm(Vec2 mm) const { return {mm.x / cell_w, mm.y / cell_h}; }

  // u in [0, 1): multiplying by powers of two is exact, the cast truncates.
  static double Quantize(double u) {
    constexpr double kScale = 281474976710656.0;  // 2^48
    return static_cast<double>(static_cast<int64_t>(u * kScale + 0.5)) * (1.0 / kScale);
  }
};

}  // namespace glassgen
