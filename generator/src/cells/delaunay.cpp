#include "cells/delaunay.h"

#include <algorithm>
#include <cmath>

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include "util/error.h"

namespace glassgen {

namespace {
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vb = CGAL::Triangulation_vertex_base_with_info_2<int, K>;
using Tds = CGAL::Triangulation_data_structure_2<Vb>;
using DT = CGAL::Delaunay_triangulation_2<K, Tds>;
// Position along a Hilbert curve of order 16 of (x, y) in [0, 1]^2.
uint64_t HilbertIndex(double x, double y) {
  const uint32_t n = 1u << 16;
  uint32_t ix = static_cast<uint32_t>(std::clamp(x, 0.0, 1.0) * (n - 1));
  uint32_t iy = static_cast<uint32_t>(std::clamp(y, 0.0, 1.0) * (n - 1));
  uint64_t d = 0;
  for (uint32_t s = n / 2; s > 0; s /= 2) {
    const uint32_t rx = (ix & s) > 0, ry = (iy & s) > 0;
    d += static_cast<uint64_t>(s) * s * ((3 * rx) ^ ry);
    if (ry == 0) {
      if (rx == 1) ix = n - 1 - ix, iy = n - 1 - iy;
      std::swap(ix, iy);
    }
  }
  return d;
}

}  // namespace

struct SiteDelaunay::Impl {
  DT dt;
  std::vector<DT::Vertex_handle> handle;  // per real site
  std::vector<K::Point_2> point;          // per label: real sites, then the 4 virtual ones
  int n = 0;
  int label(DT::Vertex_handle v) const { return v->info() >= 0 ? v->info() : n - 1 - v->info(); }
  // Circumcentre of three labelled points, computed in ascending label order:
  // a face's own vertex order depends on its history, and rounding on the order.
  Vec2 Circumcentre(int a, int b, int c) const {
    if (a > b) std::swap(a, b);
    if (b > c) std::swap(b, c);
    if (a > b) std::swap(a, b);
    const K::Point_2 p = CGAL::circumcenter(point[size_t(a)], point[size_t(b)], point[size_t(c)]);
    return {p.x(), p.y()};
  }
  Vec2 Circumcentre(DT::Face_handle f) const {
    return Circumcentre(label(f->vertex(0)), label(f->vertex(1)), label(f->vertex(2)));
  }
};

SiteDelaunay::SiteDelaunay(const std::vector<Vec2>& sites, const Polygon& window)
    : impl_(std::make_unique<Impl>()), sites_(sites) {
  double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
  auto grow = [&](Vec2 p) { x0 = std::min(x0, p.x), x1 = std::max(x1, p.x), y0 = std::min(y0, p.y), y1 = std::max(y1, p.y); };
  for (Vec2 p : sites) grow(p);
  for (Vec2 p : window) grow(p);
  const double cx = 0.5 * (x0 + x1), cy = 0.5 * (y0 + y1);
  const double r = 4 * std::max(std::hypot(x1 - x0, y1 - y0), 1.0);
  std::vector<std::pair<K::Point_2, int>> pts;
  pts.reserve(sites.size() + 4);
  for (size_t k = 0; k < sites.size(); ++k) pts.push_back({K::Point_2(sites[k].x, sites[k].y), static_cast<int>(k)});
  pts.push_back({K::Point_2(cx + r, cy), -1});
  pts.push_back({K::Point_2(cx, cy + r), -2});
  pts.push_back({K::Point_2(cx - r, cy), -3});
  pts.push_back({K::Point_2(cx, cy - r), -4});
  impl_->n = static_cast<int>(sites.size());
  for (const auto& p : pts) impl_->point.push_back(p.first);
  // CGAL's range insertion shuffles with a global random state: the same
  // sites could give differently laid out triangulations and so different
  // iteration orders. Insert along a Hilbert curve, each point located from
  // the last one: deterministic and as fast.
  std::vector<std::pair<uint64_t, size_t>> order(pts.size());
  for (size_t k = 0; k < pts.size(); ++k) {
    const double qx = (pts[k].first.x() - (cx - r)) / (2 * r), qy = (pts[k].first.y() - (cy - r)) / (2 * r);
    order[k] = {HilbertIndex(qx, qy), k};
  }
  std::sort(order.begin(), order.end());
  DT::Vertex_handle last;
  for (const auto& o : order) {
    const auto& pt = pts[o.second];
    last = last == DT::Vertex_handle() ? impl_->dt.insert(pt.first) : impl_->dt.insert(pt.first, last->face());
    last->info() = pt.second;
  }
  GLASSGEN_CHECK(impl_->dt.number_of_vertices() == pts.size());  // distinct sites
  impl_->handle.resize(sites.size());
  for (auto v = impl_->dt.finite_vertices_begin(); v != impl_->dt.finite_vertices_end(); ++v)
    if (v->info() >= 0) impl_->handle[static_cast<size_t>(v->info())] = v;
  off_.assign(sites.size() + 1, 0);
  adj_.clear();
  adj_.reserve(sites.size() * 6);
  for (size_t k = 0; k < sites.size(); ++k) {
    auto c = impl_->dt.incident_vertices(impl_->handle[k]), done = c;
    do {
      if (!impl_->dt.is_infinite(c) && c->info() >= 0) adj_.push_back(c->info());
    } while (++c != done);
    // Canonical order (the circulator starts wherever CGAL's memory put it).
    std::sort(adj_.begin() + off_[k], adj_.end());
    off_[k + 1] = static_cast<int>(adj_.size());
  }
}

SiteDelaunay::~SiteDelaunay() = default;

void SiteDelaunay::Cell(int i, RawCell& out) const {
  const DT& dt = impl_->dt;
  auto v = impl_->handle[static_cast<size_t>(i)];
  out.vertices.clear();
  out.keys.clear();
  out.across.clear();
  // Start after a non-degenerate edge so that every run of cocircular
  // faces is collected whole.
  auto degenerate_after = [&](DT::Face_circulator fc) {
    auto next = fc;
    ++next;
    auto opp = next->vertex(next->index(fc));
    return CGAL::side_of_oriented_circle(fc->vertex(0)->point(), fc->vertex(1)->point(), fc->vertex(2)->point(),
                                         opp->point()) == CGAL::ON_ORIENTED_BOUNDARY;
  };
  auto start = dt.incident_faces(v);
  for (auto fc = start;;) {
    GLASSGEN_CHECK(!dt.is_infinite(fc));  // the virtual sites bound every real cell
    if (!degenerate_after(fc)) {
      start = ++fc;
      break;
    }
    GLASSGEN_CHECK(++fc != start);  // not every edge can be degenerate
  }
  std::vector<int> group;
  auto fc = start;
  do {
    GLASSGEN_CHECK(!dt.is_infinite(fc));
    for (int k = 0; k < 3; ++k) group.push_back(impl_->label(fc->vertex(k)));
    if (degenerate_after(fc)) continue;
    // The run ends at fc: one vertex, the edge after it crosses to b.
    std::sort(group.begin(), group.end());
    group.erase(std::unique(group.begin(), group.end()), group.end());
    const std::array<int, 3> key{group[0], group[1], group[2]};
    group.clear();
    const int iv = fc->index(v);
    out.keys.push_back(key);
    out.across.push_back(impl_->label(fc->vertex(fc->cw(iv))));
    out.vertices.push_back(impl_->Circumcentre(key[0], key[1], key[2]));
  } while (++fc != start);
  // Start at the smallest key: the circulator's start depends on CGAL's memory.
  const size_t first = static_cast<size_t>(std::min_element(out.keys.begin(), out.keys.end()) - out.keys.begin());
  std::rotate(out.vertices.begin(), out.vertices.begin() + static_cast<long>(first), out.vertices.end());
  std::rotate(out.keys.begin(), out.keys.begin() + static_cast<long>(first), out.keys.end());
  std::rotate(out.across.begin(), out.across.begin() + static_cast<long>(first), out.across.end());
}

void SiteDelaunay::EdgeQuads(const std::function<void(int, int, int, int)>& fn) const {
  // Sorted: CGAL's face order depends on its memory layout, sums over edges must not.
  std::vector<std::array<int, 4>> quads;
  const DT& dt = impl_->dt;
  for (auto e = dt.finite_edges_begin(); e != dt.finite_edges_end(); ++e) {
    auto f = e->first;
    const int k = e->second;
    auto g = f->neighbor(k);
    if (dt.is_infinite(f) || dt.is_infinite(g)) continue;
    // f = (i, j, a) counter-clockwise with a = f->vertex(k): a is left of i->j.
    int i = f->vertex(f->ccw(k))->info(), j = f->vertex(f->cw(k))->info();
    int a = f->vertex(k)->info(), b = g->vertex(g->index(f))->info();
    if (i < 0 || j < 0 || a < 0 || b < 0) continue;
    if (i > j) std::swap(i, j), std::swap(a, b);
    quads.push_back({i, j, a, b});
  }
  std::sort(quads.begin(), quads.end());
  for (const auto& q : quads) fn(q[0], q[1], q[2], q[3]);
}

void SiteDelaunay::VoronoiEdges(const Polygon& clip, const std::function<void(int, int, Vec2, Vec2)>& fn) const {
  struct Edge {
    int i, j;
    Vec2 a, b;
  };
  std::vector<Edge> edges;
  const DT& dt = impl_->dt;
  for (auto e = dt.finite_edges_begin(); e != dt.finite_edges_end(); ++e) {
    auto f = e->first;
    const int k = e->second;
    const int i = f->vertex(f->cw(k))->info(), j = f->vertex(f->ccw(k))->info();
    if (i < 0 || j < 0) continue;
    auto g = f->neighbor(k);
    if (dt.is_infinite(f) || dt.is_infinite(g)) continue;
    Vec2 a = impl_->Circumcentre(f), b = impl_->Circumcentre(g);
    // Orient (i < j) before clipping: clipping rounds differently each way.
    if (i < j) edges.push_back({i, j, a, b});
    else edges.push_back({j, i, b, a});
    if (!ClipSegmentConvex(edges.back().a, edges.back().b, clip) || edges.back().a == edges.back().b) edges.pop_back();
  }
  // Sorted: CGAL's face order depends on its memory layout, sums over edges must not.
  std::sort(edges.begin(), edges.end(), [](const Edge& x, const Edge& y) { return x.i != y.i ? x.i < y.i : x.j < y.j; });
  for (const Edge& e : edges) fn(e.i, e.j, e.a, e.b);
}

}  // namespace glassgen
