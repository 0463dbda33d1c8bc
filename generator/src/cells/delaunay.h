// The Delaunay triangulation of arbitrary sites (CGAL Delaunay_triangulation_2,
// Epick: exact predicates, rounded circumcentres), as the site optimiser
// and the exact cell builder use it.
//
// Four virtual sites far outside (4 x the diagonal of the box holding the
// window and every site) make every real site's Voronoi cell bounded; no
// point of the window is nearer to one of them than to a real site, so
// clipped cells are exactly the true Voronoi cells.
#pragma once
#include <array>
#include <functional>
#include <memory>
#include <vector>

#include "geom/geometry.h"

namespace glassgen {

class SiteDelaunay {
 public:
  // `sites` must be pairwise distinct (CHECKed); `window` bounds the region of interest.
  SiteDelaunay(const std::vector<Vec2>& sites, const Polygon& window);
  ~SiteDelaunay();
  SiteDelaunay(const SiteDelaunay&) = delete;
  SiteDelaunay& operator=(const SiteDelaunay&) = delete;

  size_t size() const { return sites_.size(); }
  const std::vector<Vec2>& sites() const { return sites_; }
  // Delaunay neighbours of site i among the real sites (CSR, ascending).
  const int* NeighborsBegin(int i) const { return &adj_[static_cast<size_t>(off_[static_cast<size_t>(i)])]; }
  const int* NeighborsEnd(int i) const { return &adj_[static_cast<size_t>(off_[static_cast<size_t>(i) + 1])]; }

  // Nearest site to p by a greedy walk from `hint` over the Delaunay graph
  // (exact on a Delaunay triangulation up to rounding of the distances).
  int Nearest(Vec2 p, int hint) const {
    double best = Dist2(p, hint);
    for (;;) {
      int next = hint;
      for (const int* q = NeighborsBegin(hint); q != NeighborsEnd(hint); ++q) {
        const double d = Dist2(p, *q);
        if (d < best) best = d, next = *q;
      }
      if (next == hint) return hint;
      hint = next;
    }
  }

  // Unclipped Voronoi cell of site i, counter-clockwise. Sites are labelled
  // by index, the virtual ones size() + 0..3. Vertex k is named by the three
  // smallest labels of the sites on its circle (four or more when
  // cocircular: every cell names it alike) and placed at the circumcentre of
  // those three, computed in that order, so equal keys get equal positions.
  // Edge k (vertex k -> k+1) separates i from site across[k].
  struct RawCell {
    Polygon vertices;
    std::vector<std::array<int, 3>> keys;  // sorted
    std::vector<int> across;
  };
  void Cell(int i, RawCell& out) const;

  // Every Delaunay edge between real sites i < j whose two triangles have
  // real third sites k (left of i->j) and l: fn(i, j, k, l). The Voronoi
  // edge of i, j runs between the circumcentres of (i, j, k) and (i, j, l).
  void EdgeQuads(const std::function<void(int, int, int, int)>& fn) const;

  // Every Voronoi edge between two real sites i < j, clipped to the convex
  // CCW polygon `clip`: calls fn(i, j, a, b) with a != b.
  void VoronoiEdges(const Polygon& clip, const std::function<void(int, int, Vec2, Vec2)>& fn) const;

 private:
  double Dist2(Vec2 p, int i) const {
    const double dx = p.x - sites_[static_cast<size_t>(i)].x, dy = p.y - sites_[static_cast<size_t>(i)].y;
    return dx * dx + dy * dy;
  }
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::vector<Vec2> sites_;
  std::vector<int> off_, adj_;
};


}  // namespace glassgen
