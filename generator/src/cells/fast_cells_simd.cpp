// The SIMD kernel of cells/fast_cells.h, compiled once per x86 target by
// Highway's foreach_target and picked at run time (HWY_DYNAMIC_DISPATCH):
// the binary needs no -march and uses AVX-512 where the CPU has it.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "cells/fast_cells_simd.cpp"
#include "hwy/foreach_target.h"  // IWYU pragma: keep
#include "hwy/highway.h"

#include <algorithm>

#include "cells/fast_cells.h"

HWY_BEFORE_NAMESPACE();
namespace glassgen {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

constexpr int kMaxSteps = 20;  // ring length the lanes wrap before giving up (max seen: 12)

// One group of hn::Lanes(d) consecutive cells starting at column c0; lane
// results go to the step-major buffers, per-lane flags to `flag`.
template <class D>
void WrapGroup(D d, const SiteRows& rows, int64_t c0, double* cand, double* vxs, double* vys, double* gens,
               double* nsteps, double* flags) {
  using V = hn::Vec<D>;
  const size_t L = hn::Lanes(d);
  // Sites are (x, y) pairs: deinterleaved on load.
  auto load = [&](int dx, int dy, V* x, V* y) {
    hn::LoadInterleaved2(d, &rows.row[dy + 3][c0 + dx].x, *x, *y);
  };
  V px, py;
  load(0, 0, &px, &py);
  // Candidates relative to the site: exact (multiples of 2^-48 below 4).
  double* cx = cand;
  double* cy = cand + detail::kBlock * L;
  for (int k = 0; k < detail::kBlock; ++k) {
    const int dx = detail::kBlockDx[k], dy = detail::kBlockDy[k];
    V x, y;
    load(dx, dy, &x, &y);
    hn::Store(hn::Sub(hn::Add(hn::Set(d, dx), x), px), d, cx + k * L);
    hn::Store(hn::Sub(hn::Add(hn::Set(d, dy), y), py), d, cy + k * L);
  }
  V kx[4], ky[4];
  for (int k = 0; k < 4; ++k) {
    const int dx = detail::kCornerDx[k], dy = detail::kCornerDy[k];
    load(dx, dy, &kx[k], &ky[k]);
    kx[k] = hn::Sub(hn::Add(hn::Set(d, dx), kx[k]), px);
    ky[k] = hn::Sub(hn::Add(hn::Set(d, dy), ky[k]), py);
  }
  const V tol_orient = hn::Set(d, detail::kTolOrient), tol_cmp = hn::Set(d, detail::kTolCompare);
  const V zero = hn::Zero(d), one = hn::Set(d, 1.0), neg_tol_cmp = hn::Neg(tol_cmp);

  // The nearest candidate is a Delaunay neighbour with an edge of positive
  // length; a near tie goes to the exact path.
  V best = hn::Set(d, 1e300), ai = zero, ax = zero, ay = zero;
  for (int k = 0; k < detail::kBlock; ++k) {
    const V x = hn::Load(d, cx + k * L), y = hn::Load(d, cy + k * L);
    const V n2 = hn::MulAdd(x, x, hn::Mul(y, y));
    const auto m = hn::Lt(n2, best);
    best = hn::IfThenElse(m, n2, best);
    ai = hn::IfThenElse(m, hn::Set(d, k), ai);
    ax = hn::IfThenElse(m, x, ax);
    ay = hn::IfThenElse(m, y, ay);
  }
  auto exact = hn::Lt(zero, zero);  // all false
  const V tol_dist = hn::Add(best, hn::Set(d, detail::kTolDist));
  for (int k = 0; k < detail::kBlock; ++k) {
    const V x = hn::Load(d, cx + k * L), y = hn::Load(d, cy + k * L);
    const V n2 = hn::MulAdd(x, x, hn::Mul(y, y));
    exact = hn::Or(exact, hn::And(hn::Le(n2, tol_dist), hn::Ne(hn::Set(d, k), ai)));
  }
  const V a0 = ai;
  V n2a = best, steps = zero;
  auto done = hn::Lt(zero, zero), disc = done;
  for (int s = 0; s < kMaxSteps; ++s) {
    // The next neighbour counter-clockwise: the left candidate whose
    // circle through the site and a has its centre first along the edge,
    // compared division-free: t_c = N_c / (2 D_c).
    // (nb, db) = (1, 0) before the first left candidate: then v = -dk, so
    // the first one wins (a tiny dk goes to the exact path as unsure).
    V nb = one, db = zero, bx = zero, by = zero, bi = hn::Set(d, -1);
    auto unsure = hn::Lt(zero, zero);
    for (int k = 0; k < detail::kBlock; ++k) {
      const V x = hn::Load(d, cx + k * L), y = hn::Load(d, cy + k * L);
      const V dk = hn::MulSub(ax, y, hn::Mul(ay, x));                        // cross(a, c)
      const V nk = hn::MulAdd(x, hn::Sub(x, ax), hn::Mul(y, hn::Sub(y, ay)));  // c.(c - a)
      const V v = hn::MulSub(nk, db, hn::Mul(nb, dk));
      const auto self = hn::Eq(hn::Set(d, k), ai);
      const auto left = hn::Gt(dk, tol_orient);
      unsure = hn::Or(unsure, hn::AndNot(self, hn::Le(hn::Abs(dk), tol_orient)));
      unsure = hn::Or(unsure, hn::And(left, hn::Le(hn::Abs(v), tol_cmp)));
      const auto better = hn::And(left, hn::Lt(v, neg_tol_cmp));
      nb = hn::IfThenElse(better, nk, nb);
      db = hn::IfThenElse(better, dk, db);
      bx = hn::IfThenElse(better, x, bx);
      by = hn::IfThenElse(better, y, by);
      bi = hn::IfThenElse(better, hn::Set(d, k), bi);
    }
    const auto live = hn::Not(done);
    exact = hn::Or(exact, hn::And(live, hn::Or(unsure, hn::Le(db, zero))));
    // Vertex: circumcentre of (0, a, b) relative to the site.
    const V n2b = hn::MulAdd(bx, bx, hn::Mul(by, by));
    const V d2 = hn::Add(db, db);
    const V vx = hn::Div(hn::MulSub(n2a, by, hn::Mul(n2b, ay)), d2);
    const V vy = hn::Div(hn::MulSub(n2b, ax, hn::Mul(n2a, bx)), d2);
    // Ill-conditioned (a and b nearly collinear with the site): exact path.
    exact = hn::Or(exact, hn::And(live, hn::Lt(hn::Mul(d2, d2), hn::Mul(hn::Set(d, 1e-10), hn::Mul(n2a, n2b)))));
    // Disc test: the empty disc of the vertex must not reach a site outside
    // the block: the lattice cells beyond [-2, 3)^2 (a box test) and the
    // four corner sites (tested directly).
    const V r2 = hn::MulAdd(vx, vx, hn::Mul(vy, vy));
    const V r2m = hn::MulAdd(r2, hn::Set(d, 1 + 1e-9), hn::Set(d, 1e-12));
    const V lx = hn::Add(px, vx), ly = hn::Add(py, vy);
    const V three = hn::Set(d, 3.0), two = hn::Set(d, 2.0);
    const V gap = hn::Min(hn::Min(hn::Sub(three, lx), hn::Add(lx, two)), hn::Min(hn::Sub(three, ly), hn::Add(ly, two)));
    auto out = hn::Or(hn::Lt(gap, hn::Set(d, 1e-9)), hn::Lt(hn::Mul(gap, gap), r2m));
    for (int k = 0; k < 4; ++k) {
      const V ex = hn::Sub(vx, kx[k]), ey = hn::Sub(vy, ky[k]);
      out = hn::Or(out, hn::Lt(hn::MulAdd(ex, ex, hn::Mul(ey, ey)), r2m));
    }
    disc = hn::Or(disc, hn::And(live, out));
    hn::Store(vx, d, vxs + s * L);
    hn::Store(vy, d, vys + s * L);
    hn::Store(bi, d, gens + s * L);
    steps = hn::IfThenElse(live, hn::Set(d, s + 1), steps);
    done = hn::Or(done, hn::Eq(bi, a0));
    ai = bi, ax = bx, ay = by, n2a = n2b;
    if (hn::AllTrue(d, hn::Or(done, exact))) break;
  }
  exact = hn::Or(exact, hn::Not(done));
  hn::Store(steps, d, nsteps);
  hn::Store(hn::IfThenElse(exact, hn::Set(d, detail::kLaneExact), hn::IfThenElseZero(disc, one)), d, flags);
}

void RowCellsImpl(const SiteRows& rows, int64_t count, RowCells& out) {
  const hn::ScalableTag<double> d;
  const size_t L = hn::Lanes(d);
  constexpr size_t kMaxL = HWY_MAX_BYTES / sizeof(double);
  HWY_ALIGN double cand[2 * detail::kBlock * kMaxL];
  HWY_ALIGN double vxs[kMaxSteps * kMaxL], vys[kMaxSteps * kMaxL], gens[kMaxSteps * kMaxL];
  HWY_ALIGN double nsteps[kMaxL], flags[kMaxL];
  const int64_t lanes = static_cast<int64_t>(L);
  if (count < lanes) {  // too short for one group: the exact path
    for (int64_t c = 0; c < count; ++c) detail::FinishExactCell(rows, c, out);
    return;
  }
  // Groups of L cells; the last one ends at `count` (overlapping the one
  // before), so nothing is read beyond the row's margin of 3.
  for (int64_t done = 0; done < count;) {
    const int64_t c0 = std::min(done, count - lanes);
    WrapGroup(d, rows, c0, cand, vxs, vys, gens, nsteps, flags);
    for (int64_t l = done - c0; l < lanes; ++l) {
      const size_t k = static_cast<size_t>(l);
      const detail::LaneRing ring{static_cast<int>(nsteps[k]), vxs + k, vys + k, gens + k, L};
      detail::FinishCell(rows, c0 + l, static_cast<detail::LaneFlag>(flags[k]), ring, out);
    }
    done = c0 + lanes;
  }
}

const char* TargetNameImpl() { return hwy::TargetName(HWY_TARGET); }

}  // namespace HWY_NAMESPACE
}  // namespace glassgen
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace glassgen {
HWY_EXPORT(RowCellsImpl);
HWY_EXPORT(TargetNameImpl);

namespace detail {
void RowCellsSimd(const SiteRows& rows, int64_t count, RowCells& out) {
  HWY_DYNAMIC_DISPATCH(RowCellsImpl)(rows, count, out);
}
}  // namespace detail

const char* FastCellsTarget() {
  return HWY_DYNAMIC_DISPATCH(TargetNameImpl)();
}
}  // namespace glassgen
#endif  // HWY_ONCE
