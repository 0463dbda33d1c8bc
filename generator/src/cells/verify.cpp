#include "cells/verify.h"

#include <algorithm>
#include <cmath>
#include <map>

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include "cells/site_verify.h"
#include "util/error.h"

namespace glassgen {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vb = CGAL::Triangulation_vertex_base_with_info_2<std::pair<int64_t, int64_t>, K>;
using Tds = CGAL::Triangulation_data_structure_2<Vb>;
using DT = CGAL::Delaunay_triangulation_2<K, Tds>;

using Key = std::pair<int64_t, int64_t>;  // (i, j) window-relative

}  // namespace

Layout ComputeCellsCgal(const Outline& outline, const Lattice& lattice) {
  Layout out{outline, lattice, {}, {}};
  const int64_t nx = static_cast<int64_t>(std::ceil(outline.width / lattice.cell_w));
  const int64_t ny = static_cast<int64_t>(std::ceil(outline.height / lattice.cell_h));
  // Sites of cells that can reach the window lie within 2 lattice cells of
  // it; their neighbours within 3 more. A margin of 6 keeps every needed
  // cell off the convex hull.
  const int64_t m = 6;
  std::vector<std::pair<K::Point_2, Key>> pts;
  pts.reserve(static_cast<size_t>((nx + 2 * m) * (ny + 2 * m)));
  for (int64_t j = -m; j < ny + m; ++j)
    for (int64_t i = -m; i < nx + m; ++i) {
      Vec2 s = lattice.Site(i, j);
      pts.push_back({K::Point_2(s.x, s.y), {i, j}});
    }
  DT dt(pts.begin(), pts.end());
  GLASSGEN_CHECK(dt.number_of_vertices() == pts.size());

  Polygon clip;
  for (Vec2 v : outline.polygon) clip.push_back(lattice.FromMm(v));
  const double eps = 1e-13 * std::max({1.0, static_cast<double>(nx), static_cast<double>(ny)});
  // Dense per-site storage (the reference should be fair to CGAL in benchmarks).
  const int64_t gw = nx + 2 * m;
  auto pack = [&](Key k) { return (k.second + m) * gw + (k.first + m); };
  std::vector<LabeledPolygon> raw(pts.size());
  std::vector<char> has(pts.size(), 0);
  for (auto v = dt.finite_vertices_begin(); v != dt.finite_vertices_end(); ++v) {
    const Key key = v->info();
    if (key.first < -3 || key.second < -3 || key.first > nx + 3 || key.second > ny + 3) continue;
    LabeledPolygon& poly = raw[static_cast<size_t>(pack(key))];
    auto fc = dt.incident_faces(v), done = fc;
    bool infinite = false;
    do {
      if (dt.is_infinite(fc)) { infinite = true; break; }
      const int iv = fc->index(v);
      auto b = fc->vertex(fc->cw(iv));
      auto next = fc;
      ++next;
      // The dual edge between fc and next has zero length exactly when the
      // four sites are cocircular: then b is no neighbour.
      bool degenerate = false;
      if (!dt.is_infinite(next)) {
        auto opp = next->vertex(next->index(fc));
        degenerate = CGAL::side_of_oriented_circle(fc->vertex(0)->point(), fc->vertex(1)->point(),
                                                   fc->vertex(2)->point(), opp->point()) ==
                     CGAL::ON_ORIENTED_BOUNDARY;
      }
      if (!degenerate) {
        K::Point_2 c = dt.dual(fc);
        poly.vertices.push_back({c.x(), c.y()});
        poly.labels.push_back(pack(b->info()));
      }
    } while (++fc != done);
    GLASSGEN_CHECK(!infinite);
    ClipConvex(poly, clip, -1, eps);
    MergeShortEdges(poly, kMinEdge);
    if (poly.vertices.size() < 3 || SignedArea(poly.vertices) <= 1e-12) {
      poly = {};
      continue;
    }
    has[static_cast<size_t>(pack(key))] = 1;
  }
  // Row-major order like ComputeCells: the packed index is row-major.
  std::vector<int> id_of(pts.size(), -1);
  int next_id = 0;
  for (size_t k = 0; k < pts.size(); ++k)
    if (has[k]) id_of[k] = next_id++;
  out.cells.reserve(static_cast<size_t>(next_id));
  for (size_t k = 0; k < pts.size(); ++k) {
    if (!has[k]) continue;
    const LabeledPolygon& p = raw[k];
    Cell c;
    c.i = static_cast<int64_t>(k % static_cast<size_t>(gw)) - m;
    c.j = static_cast<int64_t>(k / static_cast<size_t>(gw)) - m;
    c.site = lattice.ToMm(lattice.Site(c.i, c.j));
    for (size_t e = 0; e < p.vertices.size(); ++e) {
      c.polygon.push_back(lattice.ToMm(p.vertices[e]));
      int nb = p.labels[e] >= 0 ? id_of[static_cast<size_t>(p.labels[e])] : kBorder;
      c.edge_neighbors.push_back(nb);
      if (nb >= 0) c.neighbors.push_back(nb);
    }
    std::sort(c.neighbors.begin(), c.neighbors.end());
    c.neighbors.erase(std::unique(c.neighbors.begin(), c.neighbors.end()), c.neighbors.end());
    c.area = SignedArea(c.polygon);
    out.cells.push_back(std::move(c));
  }
  return out;
}

VerifyReport VerifyLayout(const Layout& layout, double tol) {
  if (!layout.sites.empty()) return VerifySiteCells(layout, tol);
  VerifyReport r;
  const Lattice& L = layout.lattice;
  Layout ref = ComputeCellsCgal(layout.outline, L);
  auto note = [&](const std::string& s) {
    if (r.first_problem.empty()) r.first_problem = s;
  };
  std::map<Key, int> ref_id;
  for (size_t k = 0; k < ref.cells.size(); ++k) ref_id[{ref.cells[k].i, ref.cells[k].j}] = static_cast<int>(k);
  std::map<Key, int> lay_id;
  for (size_t k = 0; k < layout.cells.size(); ++k) lay_id[{layout.cells[k].i, layout.cells[k].j}] = static_cast<int>(k);
  auto key_name = [](Key k) { return "(" + std::to_string(k.first) + ", " + std::to_string(k.second) + ")"; };
  for (auto& [k, id] : ref_id)
    if (!lay_id.count(k)) ++r.missing_cells, note("cell at lattice " + key_name(k) + " is missing from the layout");
  double area_sum = 0;
  const double sx = 1 / L.cell_w, sy = 1 / L.cell_h;
  for (size_t id = 0; id < layout.cells.size(); ++id) {
    const Cell& c = layout.cells[id];
    const Key key{c.i, c.j};
    area_sum += c.area * sx * sy;
    auto it = ref_id.find(key);
    if (it == ref_id.end()) {
      ++r.missing_cells;
      note("layout cell " + std::to_string(id) + " at lattice " + key_name(key) + " has no CGAL cell");
      continue;
    }
    const Cell& rc = ref.cells[static_cast<size_t>(it->second)];
    ++r.cells_compared;
    Vec2 s = L.Site(c.i, c.j);
    if (std::fabs(c.site.x * sx - s.x) > tol || std::fabs(c.site.y * sy - s.y) > tol)
      ++r.site_mismatches, note("cell " + std::to_string(id) + ": site differs from the lattice's");
    // Neighbours by lattice index.
    std::vector<Key> a, b;
    for (int n : c.neighbors) {
      if (n < 0 || static_cast<size_t>(n) >= layout.cells.size()) { a.push_back({INT64_MIN, n}); continue; }
      a.push_back({layout.cells[static_cast<size_t>(n)].i, layout.cells[static_cast<size_t>(n)].j});
    }
    for (int n : rc.neighbors) b.push_back({ref.cells[static_cast<size_t>(n)].i, ref.cells[static_cast<size_t>(n)].j});
    std::sort(a.begin(), a.end());
    std::sort(b.begin(), b.end());
    if (a != b) ++r.neighbor_mismatches, note("cell " + std::to_string(id) + " at lattice " + key_name(key) + ": neighbour sets differ");
    // Vertices: same count, matched cyclically from the nearest start.
    if (c.polygon.size() != rc.polygon.size()) {
      ++r.vertex_count_mismatches;
      note("cell " + std::to_string(id) + ": " + std::to_string(c.polygon.size()) + " vertices, CGAL " +
           std::to_string(rc.polygon.size()));
      continue;
    }
    const size_t n = c.polygon.size();
    auto dist = [&](Vec2 p, Vec2 q) { return std::hypot((p.x - q.x) * sx, (p.y - q.y) * sy); };
    size_t shift = 0;
    double best = INFINITY;
    for (size_t k = 0; k < n; ++k) {
      double d = dist(c.polygon[0], rc.polygon[k]);
      if (d < best) best = d, shift = k;
    }
    double dev = 0;
    for (size_t k = 0; k < n; ++k) dev = std::max(dev, dist(c.polygon[k], rc.polygon[(k + shift) % n]));
    r.max_vertex_dev = std::max(r.max_vertex_dev, dev);
    if (dev > tol) note("cell " + std::to_string(id) + ": vertex deviation " + std::to_string(dev));
    r.max_area_error = std::max(r.max_area_error, std::fabs(c.area - rc.area) * sx * sy);
  }
  const double outline_area = layout.outline.Area() * sx * sy;
  r.area_sum_rel_error = std::fabs(area_sum - outline_area) / outline_area;
  return r;
}

}  // namespace glassgen
