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
// The same types as cells/delaunay.cpp (each vertex's info is an int): the
// two files are compiled as one unity file, so CGAL is instantiated once.
using Vb = CGAL::Triangulation_vertex_base_with_info_2<int, K>;
using Tds = CGAL::Triangulation_data_structure_2<Vb>;
using DT = CGAL::Delaunay_triangulation_2<K, Tds>;

using Key = std::pair<int64_t, int64_t>;  // (i, j) window-relative

}  // namespace

std::vector<ReferenceCell> ComputeCellsCgal(const Outline& outline, const Lattice& lattice) {
  std::vector<ReferenceCell> out;
  const int64_t nx = static_cast<int64_t>(std::ceil(outline.width / lattice.cell_w));
  const int64_t ny = static_cast<int64_t>(std::ceil(outline.height / lattice.cell_h));
  // Sites of cells that can reach the window lie within 2 lattice cells of
  // it; their neighbours within 3 more. A margin of 6 keeps every needed
  // cell off the convex hull.
  const int64_t m = 6;
  // Each site's info is its packed index (row-major, as below).
  const int64_t gw = nx + 2 * m;
  GLASSGEN_CHECK(gw * (ny + 2 * m) < INT32_MAX);
  std::vector<std::pair<K::Point_2, int>> pts;
  pts.reserve(static_cast<size_t>(gw * (ny + 2 * m)));
  for (int64_t j = -m; j < ny + m; ++j)
    for (int64_t i = -m; i < nx + m; ++i) {
      Vec2 s = lattice.Site(i, j);
      pts.push_back({K::Point_2(s.x, s.y), static_cast<int>((j + m) * gw + (i + m))});
    }
  DT dt(pts.begin(), pts.end());
  GLASSGEN_CHECK(dt.number_of_vertices() == pts.size());

  Polygon clip;
  for (Vec2 v : outline.polygon) clip.push_back(lattice.FromMm(v));
  const double eps = 1e-13 * std::max({1.0, static_cast<double>(nx), static_cast<double>(ny)});
  // Dense per-site storage (the reference should be fair to CGAL in benchmarks).
  std::vector<LabeledPolygon> raw(pts.size());
  std::vector<char> has(pts.size(), 0);
  for (auto v = dt.finite_vertices_begin(); v != dt.finite_vertices_end(); ++v) {
    const int64_t i = v->info() % gw - m, j = v->info() / gw - m;
    if (i < -3 || j < -3 || i > nx + 3 || j > ny + 3) continue;
    LabeledPolygon& poly = raw[static_cast<size_t>(v->info())];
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
        poly.labels.push_back(b->info());
      }
    } while (++fc != done);
    GLASSGEN_CHECK(!infinite);
    ClipConvex(poly, clip, -1, eps);
    MergeShortEdges(poly, kMinEdge);
    if (poly.vertices.size() < 3 || SignedArea(poly.vertices) <= 1e-12) {
      poly = {};
      continue;
    }
    has[static_cast<size_t>(v->info())] = 1;
  }
  // Row-major order like ComputeCells: the packed index is row-major.
  std::vector<int> id_of(pts.size(), -1);
  int next_id = 0;
  for (size_t k = 0; k < pts.size(); ++k)
    if (has[k]) id_of[k] = next_id++;
  out.reserve(static_cast<size_t>(next_id));
  for (size_t k = 0; k < pts.size(); ++k) {
    if (!has[k]) continue;
    const LabeledPolygon& p = raw[k];
    ReferenceCell c;
    c.index.i = static_cast<int32_t>(static_cast<int64_t>(k % static_cast<size_t>(gw)) - m);
    c.index.j = static_cast<int32_t>(static_cast<int64_t>(k / static_cast<size_t>(gw)) - m);
    for (size_t e = 0; e < p.vertices.size(); ++e) {
      c.polygon.push_back(lattice.ToMm(p.vertices[e]));
      const int nb = p.labels[e] >= 0 ? id_of[static_cast<size_t>(p.labels[e])] : kBorder;
      if (nb >= 0) c.neighbors.push_back(nb);
    }
    std::sort(c.neighbors.begin(), c.neighbors.end());
    c.neighbors.erase(std::unique(c.neighbors.begin(), c.neighbors.end()), c.neighbors.end());
    c.area = SignedArea(c.polygon);
    out.push_back(std::move(c));
  }
  return out;
}

namespace {

// Same vertices up to a cyclic shift; the largest deviation (lattice units).
double VertexDeviation(const Polygon& a, const Polygon& b, double sx, double sy) {
  const size_t n = a.size();
  auto dist = [&](Vec2 p, Vec2 q) { return std::hypot((p.x - q.x) * sx, (p.y - q.y) * sy); };
  size_t shift = 0;
  double best = INFINITY;
  for (size_t k = 0; k < n; ++k) {
    const double d = dist(a[0], b[k]);
    if (d < best) best = d, shift = k;
  }
  double dev = 0;
  for (size_t k = 0; k < n; ++k) dev = std::max(dev, dist(a[k], b[(k + shift) % n]));
  return dev;
}

}  // namespace

VerifyReport VerifyLayout(const Layout& layout, double tol) {
  if (!layout.sites.empty()) return VerifySiteCells(layout, tol);
  VerifyReport r;
  const Lattice& L = layout.lattice;
  const Subdivision& sub = layout.subdivision;
  const std::vector<ReferenceCell> ref = ComputeCellsCgal(layout.outline, L);
  auto note = [&](const std::string& s) {
    if (r.first_problem.empty()) r.first_problem = s;
  };
  r.topology = CheckSubdivision(sub);
  if (!r.topology.empty()) note("topology: " + r.topology);
  std::map<Key, int> ref_id, lay_id;
  for (size_t k = 0; k < ref.size(); ++k) ref_id[{ref[k].index.i, ref[k].index.j}] = static_cast<int>(k);
  for (CellView c : sub.cells()) lay_id[{c.index().i, c.index().j}] = c.id();
  auto key_name = [](Key k) { return "(" + std::to_string(k.first) + ", " + std::to_string(k.second) + ")"; };
  for (auto& [k, id] : ref_id)
    if (!lay_id.count(k)) ++r.missing_cells, note("cell at lattice " + key_name(k) + " is missing from the layout");
  double area_sum = 0;
  const double sx = 1 / L.cell_w, sy = 1 / L.cell_h;
  for (CellView c : sub.cells()) {
    const std::string cell = "cell " + std::to_string(c.id());
    const Key key{c.index().i, c.index().j};
    area_sum += c.area() * sx * sy;
    auto it = ref_id.find(key);
    if (it == ref_id.end()) {
      ++r.missing_cells;
      note("layout " + cell + " at lattice " + key_name(key) + " has no CGAL cell");
      continue;
    }
    const ReferenceCell& rc = ref[static_cast<size_t>(it->second)];
    ++r.cells_compared;
    const Vec2 s = L.Site(key.first, key.second);
    if (std::fabs(c.site().x * sx - s.x) > tol || std::fabs(c.site().y * sy - s.y) > tol)
      ++r.site_mismatches, note(cell + ": site differs from the lattice's");
    // Neighbours by lattice index.
    std::vector<Key> a, b;
    for (int n : c.Neighbors()) {
      if (n < 0 || n >= sub.cell_count()) { a.push_back({INT64_MIN, n}); continue; }
      a.push_back({sub.index[static_cast<size_t>(n)].i, sub.index[static_cast<size_t>(n)].j});
    }
    for (int n : rc.neighbors) b.push_back({ref[static_cast<size_t>(n)].index.i, ref[static_cast<size_t>(n)].index.j});
    std::sort(a.begin(), a.end());
    std::sort(b.begin(), b.end());
    if (a != b) ++r.neighbor_mismatches, note(cell + " at lattice " + key_name(key) + ": neighbour sets differ");
    // Vertices: same count, matched cyclically from the nearest start.
    const Polygon poly = c.polygon();
    if (poly.size() != rc.polygon.size()) {
      ++r.vertex_count_mismatches;
      note(cell + ": " + std::to_string(poly.size()) + " vertices, CGAL " + std::to_string(rc.polygon.size()));
      continue;
    }
    const double dev = VertexDeviation(poly, rc.polygon, sx, sy);
    r.max_vertex_dev = std::max(r.max_vertex_dev, dev);
    if (dev > tol) note(cell + ": vertex deviation " + std::to_string(dev));
    r.max_area_error = std::max(r.max_area_error, std::fabs(c.area() - rc.area) * sx * sy);
  }
  const double outline_area = layout.outline.Area() * sx * sy;
  r.area_sum_rel_error = std::fabs(area_sum - outline_area) / outline_area;
  VerifyCurves(layout, r);
  return r;
}

}  // namespace glassgen
