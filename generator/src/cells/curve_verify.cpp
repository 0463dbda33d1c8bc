// VerifyCurves (verify.h): a curved layout checked as a planar subdivision.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>

#include "cells/verify.h"

namespace glassgen {

namespace {

// One arc of the net with the edge it belongs to and that edge's end vertices.
struct NetArc {
  Arc arc;
  int edge, va, vb;
};

std::vector<NetArc> NetArcs(const Subdivision& s) {
  std::vector<NetArc> out;
  std::vector<Arc> arcs;
  int edge = 0;
  for (CellView c : s.cells())
    for (int k = 0; k < c.size(); ++k) {
      const int nb = c.across(k);
      if (nb != kBorder && nb < c.id()) continue;  // each shared edge once, from its lower cell
      arcs.clear();
      c.EdgeArcs(k, arcs);
      for (const Arc& a : arcs) out.push_back({a, edge, c.vertex_id(k), c.vertex_id((k + 1) % c.size())});
      ++edge;
    }
  return out;
}

// Box of an arc: its chord's ends widened by its sagitta (the arc lies within).
void ArcBox(const Arc& a, double box[4]) {
  const double pad = ArcSagitta(a);
  box[0] = std::min(a.a.x, a.b.x) - pad, box[1] = std::min(a.a.y, a.b.y) - pad;
  box[2] = std::max(a.a.x, a.b.x) + pad, box[3] = std::max(a.a.y, a.b.y) + pad;
}

// Pairs of arcs of different edges that meet other than at a shared end.
size_t CountCrossings(const Subdivision& s, const Lattice& lattice, std::string* first) {
  const std::vector<NetArc> net = NetArcs(s);
  const double cell = std::max(lattice.cell_w, lattice.cell_h);
  double scale = 0;
  for (Vec2 v : s.vertices) scale = std::max({scale, std::fabs(v.x), std::fabs(v.y)});
  const double ignore = 1e-6 * std::max(1.0, scale);
  std::map<std::pair<int64_t, int64_t>, std::vector<int>> grid;
  for (size_t i = 0; i < net.size(); ++i) {
    double b[4];
    ArcBox(net[i].arc, b);
    for (int64_t gx = static_cast<int64_t>(std::floor(b[0] / cell)); gx <= static_cast<int64_t>(std::floor(b[2] / cell)); ++gx)
      for (int64_t gy = static_cast<int64_t>(std::floor(b[1] / cell)); gy <= static_cast<int64_t>(std::floor(b[3] / cell)); ++gy)
        grid[{gx, gy}].push_back(static_cast<int>(i));
  }
  std::set<std::pair<int, int>> met;
  const Vec2 far{INFINITY, 0};
  for (const auto& [key, list] : grid)
    for (size_t x = 0; x < list.size(); ++x)
      for (size_t y = x + 1; y < list.size(); ++y) {
        const NetArc &u = net[static_cast<size_t>(list[x])], &w = net[static_cast<size_t>(list[y])];
        if (u.edge == w.edge) continue;  // one edge's own arcs: its rings' check
        int shared = -1;
        for (int v : {u.va, u.vb})
          if (v == w.va || v == w.vb) shared = v;
        const Vec2 skip = shared >= 0 ? s.vertices[static_cast<size_t>(shared)] : far;
        if (!ArcsMeet(u.arc, w.arc, skip, shared >= 0 ? ignore : -1)) continue;
        if (met.insert({std::min(u.edge, w.edge), std::max(u.edge, w.edge)}).second && first->empty()) {
          char buf[160];
          std::snprintf(buf, sizeof buf, "edges near (%.3f, %.3f) and (%.3f, %.3f) mm cross or touch", u.arc.a.x,
                        u.arc.a.y, w.arc.a.x, w.arc.a.y);
          *first = buf;
        }
      }
  return met.size();
}

}  // namespace

void VerifyCurves(const Layout& layout, VerifyReport& r) {
  const Subdivision& s = layout.subdivision;
  if (!s.curved() || !r.topology.empty()) return;
  auto note = [&](const std::string& what) {
    if (r.first_problem.empty()) r.first_problem = what;
  };
  r.curves = static_cast<size_t>(s.curve_count());
  for (int k = 0; k < s.curve_count(); ++k) {
    const double band = CurveBandRatio(s, k);
    r.max_band = std::max(r.max_band, band);
    if (!(band <= kCurveBand)) ++r.out_of_band, note("curve " + std::to_string(k) + " leaves its band");
  }
  const std::vector<double> areas = CurvedAreas(s);
  double sum = 0;
  for (int c = 0; c < s.cell_count(); ++c) {
    sum += areas[static_cast<size_t>(c)];
    if (!(areas[static_cast<size_t>(c)] > 0)) ++r.nonpositive_areas, note("cell " + std::to_string(c) + ": curved area not positive");
    if (!CellRingSimple(s, c)) ++r.rings_not_simple, note("cell " + std::to_string(c) + ": its ring of arcs is not simple");
  }
  const double outline = layout.outline.Area();
  r.curved_area_rel_error = std::fabs(sum - outline) / outline;
  if (!(r.curved_area_rel_error <= 1e-9)) note("curved cell areas do not sum to the outline's");
  std::string first;
  r.crossings = CountCrossings(s, layout.lattice, &first);
  if (!first.empty()) note(first);
}

}  // namespace glassgen
