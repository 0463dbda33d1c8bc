// The nudge's local model (design/nudge_local.h): cells built nearest
// candidate first with an early stop are the cells of all candidates; a
// neighbourhood's cached violations with one site moved match recomputing
// them; and the waves of flagged sites give the same sites on any number of
// threads.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "cells/delaunay.h"
#include "design/nudge.h"
#include "design/nudge_local.h"
#include "photo/placement.h"

namespace glassgen {
namespace {

// The cell from every candidate in index order (no early stop), the way it
// is defined.
LabeledPolygon ReferenceCell(const Outline& ol, const std::vector<Vec2>& s, int c, const std::vector<int>& cand,
                             const NudgeOptions& o) {
  const Vec2 w{1 / (o.axis_scale.x * o.axis_scale.x), 1 / (o.axis_scale.y * o.axis_scale.y)};
  LabeledPolygon poly;
  for (size_t e = 0; e < ol.polygon.size(); ++e) {
    poly.vertices.push_back(ol.polygon[e] - s[size_t(c)]);
    poly.labels.push_back(-1 - static_cast<long long>(e));
  }
  for (int j : cand) {
    if (j == c) continue;
    const Vec2 d = s[size_t(j)] - s[size_t(c)], n{w.x * d.x, w.y * d.y};
    ClipHalfPlane(poly, n, 0.5 * Dot(n, d), j, 0);
  }
  for (Vec2& v : poly.vertices) v = v + s[size_t(c)];
  MergeShortEdges(poly, 1e-9 * std::max(1.0, ol.width + ol.height));
  MergeSameLabelRuns(poly);
  return poly;
}

std::vector<Vec2> Jittered(const Outline& ol, int n, uint64_t seed) {
  std::vector<Vec2> s = InitialSites(ol.polygon, n, 1, seed);
  std::mt19937 rng(static_cast<unsigned>(seed));
  std::uniform_real_distribution<double> u(-3, 3);
  for (Vec2& p : s) {
    const Vec2 q{p.x + u(rng), p.y + u(rng)};
    if (ContainsConvex(ol.polygon, q)) p = q;
  }
  return s;
}

std::vector<int> All(size_t n) {
  std::vector<int> v(n);
  for (size_t k = 0; k < n; ++k) v[k] = static_cast<int>(k);
  return v;
}

TEST(NudgeLocal, NearestFirstCellsAreTheCellsOfAllCandidates) {
  for (const OutlineKind kind : {OutlineKind::Rect, OutlineKind::Rose}) {
    const Outline ol = MakeOutline(kind, 300, 300, 0.1);
    for (const Vec2 scale : {Vec2{1, 1}, Vec2{1.4, 1 / 1.4}}) {
      NudgeOptions o;
      o.axis_scale = scale;
      const nudge::Frame f{ol, ol.polygon, o};
      const std::vector<Vec2> s = Jittered(ol, 80, 3);
      const std::vector<int> cand = All(s.size());
      for (int c = 0; c < int(s.size()); ++c) {
        const LabeledPolygon ref = ReferenceCell(ol, s, c, cand, o), got = nudge::NearCell(f, s, c, cand);
        ASSERT_EQ(got.vertices.size(), ref.vertices.size()) << "cell " << c;
        ASSERT_NEAR(SignedArea(got.vertices), SignedArea(ref.vertices), 1e-9 * SignedArea(ref.vertices)) << c;
        // The same edges: the same neighbour sets, in the same cyclic order.
        std::vector<long long> a = got.labels, b = ref.labels;
        std::rotate(b.begin(), std::find(b.begin(), b.end(), a.front()), b.end());
        EXPECT_EQ(a, b) << "cell " << c;
      }
    }
  }
}

TEST(NudgeLocal, CachedNeighbourhoodMatchesRecomputing) {
  const Outline ol = MakeOutline(OutlineKind::Rect, 300, 300, 0.1);
  NudgeOptions o;
  const Polygon inner = nudge::InnerOutline(ol, o);
  const nudge::Frame f{ol, inner, o};
  std::vector<Vec2> s = Jittered(ol, 90, 5);
  const SiteDelaunay dt(s, ol.polygon);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> dir(0, 2 * M_PI);
  for (int k = 0; k < int(s.size()); k += 3) {
    std::vector<int> cells{k};
    for (const int* q = dt.NeighborsBegin(k); q != dt.NeighborsEnd(k); ++q) cells.push_back(*q);
    nudge::Hood hood(f, cells, All(s.size()));
    const double v0 = hood.Refresh(s);
    EXPECT_GE(v0, 0);
    for (int m : cells)
      for (double r : {1e-3, 0.5, 8.0}) {
        const double a = dir(rng);
        const Vec2 to{s[size_t(m)].x + r * std::cos(a), s[size_t(m)].y + r * std::sin(a)};
        if (!ContainsConvex(ol.polygon, to)) continue;
        const double cached = hood.With(s, m, to);
        std::vector<Vec2> moved = s;
        moved[size_t(m)] = to;
        nudge::Hood fresh(f, cells, All(s.size()));
        const double full = fresh.Refresh(moved);
        EXPECT_NEAR(cached, full, 1e-9 * (1 + full)) << "site " << m << " moved " << r << " mm in hood " << k;
      }
    EXPECT_EQ(hood.Total(), v0);  // With keeps nothing
  }
}

TEST(NudgeLocal, SameSitesForAnyThreadCount) {
  const Outline ol = MakeOutline(OutlineKind::Rect, 400, 400, 0.1);
  std::vector<Vec2> start = InitialSites(ol.polygon, 200, 5, 9);
  for (int k = 0; k < 40; k += 2) start[size_t(k)] = start[size_t(k + 1)] + Vec2{3, 2};  // crowded pairs
  auto flagged = [&](const std::vector<Vec2>& sites) {
    std::vector<int> bad;
    const std::vector<int> all = All(sites.size());
    for (int k = 0; k < int(sites.size()); ++k)
      if (LocalViolation(ol, sites, k, all, NudgeOptions{}) > 0) bad.push_back(k);
    return bad;
  };
  ASSERT_GT(flagged(start).size(), 10u);
  std::vector<std::vector<Vec2>> results;
  for (int threads : {1, 2, 3}) {
    NudgeOptions o;
    o.threads = threads;
    std::vector<Vec2> s = start;
    const NudgeResult r = NudgeSites(ol, s, o, flagged);
    EXPECT_GT(r.moves, 0);
    results.push_back(s);
  }
  for (size_t t = 1; t < results.size(); ++t)
    for (size_t k = 0; k < start.size(); ++k) {
      EXPECT_EQ(results[t][k].x, results[0][k].x) << "site " << k << ", run " << t;
      EXPECT_EQ(results[t][k].y, results[0][k].y) << "site " << k << ", run " << t;
    }
}

}  // namespace
}  // namespace glassgen
