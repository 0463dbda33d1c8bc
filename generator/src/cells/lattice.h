// Jittered-grid sites. One site per lattice cell (i, j); in lattice units the
// site is (i + u, j + v) with u, v = 0.5 + jitter * (h - 0.5), h in [0, 1)
// from HashLattice(i, j, seed). u and v are rounded to multiples of 2^-48,
// so local coordinates (dx + u) for small integer dx are exact doubles and
// every cell's local frame is an exact integer translate of its neighbours'.
//
// --fix-small nudge moves some sites (Lattice::moved): a moved site keeps its
// lattice cell (offset in [0, 1)^2, quantised like the hashed ones), so every
// exactness argument above (and the kernel's in cells/fast_cells.h, which
// needs only offsets in [0, 1)) holds for the moved sites unchanged.
#pragma once
#include <cmath>
#include <cstdint>
#include <map>
#include <utility>

#include "geom/geometry.h"
#include "util/hash.h"

namespace glassgen {

struct Lattice {
  double cell_w = 50, cell_h = 50;  // S x T, mm
  double jitter = 1;                // 0..1
  uint64_t seed = 1;
  int64_t origin_i = 0, origin_j = 0;  // lattice index of the window's lower-left corner
  // Moved sites: window-relative index -> offset in its cell (see above).
  using Moved = std::map<std::pair<int64_t, int64_t>, Vec2>;
  Moved moved;

  // Offset of site (i, j) inside its lattice cell, each coordinate in [0, 1).
  // (i, j) are window-relative; the absolute index (origin + i) is hashed.
  Vec2 SiteOffset(int64_t i, int64_t j) const {
    if (!moved.empty()) {
      const auto it = moved.find({i, j});
      if (it != moved.end()) return it->second;
    }
    return HashedOffset(i, j);
  }
  // The offset before any move.
  Vec2 HashedOffset(int64_t i, int64_t j) const {
    auto h = HashLattice(origin_i + i, origin_j + j, seed, /*stream=*/0);
    return {Quantize(0.5 + jitter * (UnitFromBits(h[0]) - 0.5)),
            Quantize(0.5 + jitter * (UnitFromBits(h[1]) - 0.5))};
  }
  // Whether an offset may stand for a moved site: finite, in [0, 1)^2, on the 2^-48 grid.
  static bool ValidOffset(Vec2 u) {
    return u.x >= 0 && u.x < 1 && u.y >= 0 && u.y < 1 && Quantize(u.x) == u.x && Quantize(u.y) == u.y;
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
