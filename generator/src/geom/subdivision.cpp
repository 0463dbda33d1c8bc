#include "geom/subdivision.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <unordered_map>

#include "util/error.h"

namespace glassgen {

// ---- CellView ---------------------------------------------------------------

Polygon CellView::polygon() const {
  Polygon p(static_cast<size_t>(n_));
  for (int k = 0; k < n_; ++k) p[static_cast<size_t>(k)] = vertex(k);
  return p;
}

void CellView::EdgeArcs(int k, std::vector<Arc>& out) const {
  const Vec2 a = vertex(k), b = vertex((k + 1) % n_);
  const int h = begin_ + k;
  const int id = s_->edge_curve.empty() ? -1 : s_->edge_curve[static_cast<size_t>(h)];
  if (id < 0) {
    out.push_back({a, b, 0});
    return;
  }
  const size_t q0 = static_cast<size_t>(s_->curve_begin[static_cast<size_t>(id)]);
  const size_t q1 = static_cast<size_t>(s_->curve_begin[static_cast<size_t>(id) + 1]);
  const size_t j0 = q0 - static_cast<size_t>(id);
  const bool forward = s_->curve_owner[static_cast<size_t>(id)] == h;
  Vec2 from = a;
  for (size_t i = 0; i < q1 - q0; ++i) {
    // Backwards: arc i is the stored arc (count - 1 - i), reversed.
    const size_t q = forward ? q0 + i : q1 - 1 - i;
    const size_t last = q1 - q0 - 1;
    const Vec2 to = i == last ? b : s_->curve_joint[j0 + (forward ? i : last - 1 - i)];
    out.push_back({from, to, forward ? s_->curve_bulge[q] : -s_->curve_bulge[q]});
    from = to;
  }
}

ArcRing CellView::Ring() const {
  ArcRing ring;
  std::vector<Arc> arcs;
  for (int k = 0; k < n_; ++k) {
    arcs.clear();
    EdgeArcs(k, arcs);
    for (size_t i = 0; i < arcs.size(); ++i) {
      ring.points.push_back(arcs[i].a);
      ring.bulges.push_back(arcs[i].bulge);
      ring.smooth.push_back(i > 0);
    }
  }
  return ring;
}

std::vector<double> CellView::RingInsets(double inner, double border) const {
  std::vector<double> dist;
  std::vector<Arc> arcs;
  for (int k = 0; k < n_; ++k) {
    arcs.clear();
    EdgeArcs(k, arcs);
    dist.insert(dist.end(), arcs.size(), across(k) == kBorder ? border : inner);
  }
  return dist;
}

std::vector<int> CellView::Across() const {
  std::vector<int> out(static_cast<size_t>(n_));
  for (int k = 0; k < n_; ++k) out[static_cast<size_t>(k)] = across(k);
  return out;
}

std::vector<int> CellView::Neighbors() const {
  std::vector<int> out;
  for (int k = 0; k < n_; ++k)
    if (across(k) != kBorder) out.push_back(across(k));
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

// ---- Curves -----------------------------------------------------------------

int AddEdgeCurve(Subdivision& s, int h, const std::vector<Vec2>& joints, const std::vector<double>& bulges) {
  GLASSGEN_CHECK(bulges.size() == joints.size() + 1);
  if (s.edge_curve.empty()) s.edge_curve.assign(s.ring.size(), -1);
  const int id = s.curve_count();
  s.curve_owner.push_back(h);
  s.curve_bulge.insert(s.curve_bulge.end(), bulges.begin(), bulges.end());
  s.curve_joint.insert(s.curve_joint.end(), joints.begin(), joints.end());
  s.curve_begin.push_back(static_cast<int32_t>(s.curve_bulge.size()));
  s.edge_curve[static_cast<size_t>(h)] = id;
  const int t = s.twin[static_cast<size_t>(h)];
  if (t >= 0) s.edge_curve[static_cast<size_t>(t)] = id;
  return id;
}

void ClearCurves(Subdivision& s) {
  Release(s.edge_curve), Release(s.curve_owner), Release(s.curve_bulge), Release(s.curve_joint);
  s.curve_begin.assign(1, 0);
}

std::vector<double> CurvedAreas(const Subdivision& s) {
  std::vector<double> out(s.areas);
  if (!s.curved()) return out;
  std::vector<Arc> arcs;
  for (CellView c : s.cells()) {
    double extra = 0;
    for (int k = 0; k < c.size(); ++k) {
      if (s.edge_curve[static_cast<size_t>(c.half_edge(k))] < 0) continue;
      arcs.clear();
      c.EdgeArcs(k, arcs);
      // The curve's area against the chord: its polygon through the joints plus each arc's segment.
      for (const Arc& a : arcs) extra += 0.5 * Cross(a.a - arcs.front().a, a.b - arcs.front().a) + ArcSegmentArea(a);
    }
    out[static_cast<size_t>(c.id())] += extra;
  }
  return out;
}

double CurveBandRatio(const Subdivision& s, int k) {
  const int h = s.curve_owner[static_cast<size_t>(k)];
  int cell = static_cast<int>(std::upper_bound(s.ring_begin.begin(), s.ring_begin.end(), h) - s.ring_begin.begin()) - 1;
  const CellView c = s.cell(cell);
  std::vector<Arc> arcs;
  c.EdgeArcs(h - s.ring_begin[static_cast<size_t>(cell)], arcs);
  const Vec2 a = arcs.front().a, b = arcs.back().b, e = b - a;
  const double len = Length(e);
  if (!(len > 0)) return INFINITY;
  // An arc's farthest point from a line is an end, or where its tangent runs
  // parallel to the line (the circle's extreme along the line's normal).
  const Vec2 n{-e.y / len, e.x / len};
  double far = 0;
  for (const Arc& arc : arcs) {
    far = std::max({far, std::fabs(Dot(n, arc.a - a)), std::fabs(Dot(n, arc.b - a))});
    if (arc.bulge == 0) continue;
    const Vec2 centre = ArcCenter(arc);
    const double r = ArcRadius(arc);
    for (Vec2 d : {n, -1.0 * n}) {
      const Vec2 q = centre + r * d;
      if (ArcDistance(arc, q) <= 1e-9 * r) far = std::max(far, std::fabs(Dot(n, q - a)));
    }
  }
  return far / len;
}

bool CellRingSimple(const Subdivision& s, int c) { return RingIsSimple(s.cell(c).Ring()); }

namespace {

// The curve arrays' own invariants: sizes, ids, each curve on exactly its
// owner and the owner's twin, finite joints, bulges within a half circle.
std::string CheckCurves(const Subdivision& s) {
  if (!s.curved()) return s.edge_curve.empty() && s.curve_begin.size() == 1 ? "" : "curve arrays without curves";
  const size_t nc = s.curve_owner.size();
  if (s.edge_curve.size() != s.ring.size()) return "edge_curve differs in length from the half-edges";
  if (s.curve_begin.size() != nc + 1 || s.curve_begin.front() != 0 ||
      static_cast<size_t>(s.curve_begin.back()) != s.curve_bulge.size() || s.curve_joint.size() + nc != s.curve_bulge.size())
    return "curve offsets do not span the arcs";
  std::vector<int> uses(nc, 0);
  for (size_t h = 0; h < s.edge_curve.size(); ++h) {
    const int id = s.edge_curve[h];
    if (id < -1 || id >= static_cast<int>(nc)) return "half-edge " + std::to_string(h) + ": curve id out of range";
    if (id >= 0) ++uses[static_cast<size_t>(id)];
  }
  for (size_t k = 0; k < nc; ++k) {
    const std::string at = "curve " + std::to_string(k) + ": ";
    if (s.curve_begin[k + 1] <= s.curve_begin[k]) return at + "no arcs";
    const int h = s.curve_owner[k];
    if (h < 0 || static_cast<size_t>(h) >= s.ring.size() || s.edge_curve[static_cast<size_t>(h)] != static_cast<int>(k))
      return at + "its owner half-edge does not use it";
    const int t = s.twin[static_cast<size_t>(h)];
    if (t < 0) return at + "on a border edge (the border follows the outline)";
    if (s.edge_curve[static_cast<size_t>(t)] != static_cast<int>(k) || uses[k] != 2)
      return at + "not used by exactly its edge's two half-edges";
    for (int32_t q = s.curve_begin[k]; q < s.curve_begin[k + 1]; ++q)
      if (!(std::fabs(s.curve_bulge[static_cast<size_t>(q)]) <= 1)) return at + "bulge beyond a half circle";
  }
  for (Vec2 j : s.curve_joint)
    if (!(std::isfinite(j.x) && std::isfinite(j.y))) return "a curve joint is not finite";
  return "";
}

}  // namespace

// ---- Invariants -------------------------------------------------------------

std::string CheckSubdivision(const Subdivision& s) {
  const size_t n = s.sites.size(), h = s.ring.size();
  if (s.ring_begin.size() != n + 1 || s.index.size() != n || s.areas.size() != n)
    return "per-cell arrays differ in length";
  if (s.across.size() != h || s.twin.size() != h) return "per-half-edge arrays differ in length";
  if (s.ring_begin.front() != 0 || static_cast<size_t>(s.ring_begin.back()) != h) return "ring offsets do not span the rings";
  for (int c = 0; c < s.cell_count(); ++c) {
    const CellView cell = s.cell(c);
    const std::string at = "cell " + std::to_string(c) + ": ";
    if (cell.size() < 3) return at + "fewer than 3 vertices";
    for (int k = 0; k < cell.size(); ++k) {
      const int v = cell.vertex_id(k);
      if (v < 0 || v >= s.vertex_count()) return at + "vertex id out of range";
      for (int t = 0; t < k; ++t)
        if (cell.vertex_id(t) == v) return at + "vertex " + std::to_string(v) + " twice in the ring";
      const int nb = cell.across(k), tw = cell.twin(k);
      if (nb == kBorder) {
        if (tw != -1) return at + "border edge with a twin";
        continue;
      }
      if (nb < 0 || nb >= s.cell_count() || nb == c) return at + "across out of range";
      if (tw < s.ring_begin[static_cast<size_t>(nb)] || tw >= s.ring_begin[static_cast<size_t>(nb) + 1])
        return at + "edge " + std::to_string(k) + " has no twin in cell " + std::to_string(nb);
      const size_t t = static_cast<size_t>(tw);
      if (s.across[t] != c || s.twin[t] != cell.half_edge(k)) return at + "twin does not point back";
      if (s.ring[t] != cell.vertex_id((k + 1) % cell.size()) ||
          s.ring[static_cast<size_t>(s.Next(nb, tw))] != cell.vertex_id(k))
        return at + "twin runs between other vertices";
    }
  }
  return CheckCurves(s);
}

// ---- Builder ----------------------------------------------------------------

VertexKey VertexKey::Of(int64_t x, int64_t y, int64_t z) {
  if (x > y) std::swap(x, y);
  if (y > z) std::swap(y, z);
  if (x > y) std::swap(x, y);
  return {x, y, z};
}

void SubdivisionBuilder::BeginCell(int64_t label, Vec2 site, CellIndex index) {
  GLASSGEN_CHECK(label >= 0 && (labels_.empty() || label > labels_.back()));
  GLASSGEN_CHECK(begin_.back() == keys_.size());  // the previous cell is complete
  labels_.push_back(label);
  sites_.push_back(site);
  index_.push_back(index);
  begin_.push_back(static_cast<uint32_t>(keys_.size()));
}

void SubdivisionBuilder::AddVertex(const VertexKey& key, Vec2 pos, int64_t across_label) {
  GLASSGEN_CHECK(!labels_.empty());
  keys_.push_back(key);
  pos_.push_back(pos);
  across_.push_back(across_label);
  begin_.back() = static_cast<uint32_t>(keys_.size());
}

void SubdivisionBuilder::CancelCell() {
  GLASSGEN_CHECK(!labels_.empty());
  begin_.pop_back();
  const size_t k = begin_.back();
  keys_.resize(k), pos_.resize(k), across_.resize(k);
  labels_.pop_back(), sites_.pop_back(), index_.pop_back();
}

void SubdivisionBuilder::Append(SubdivisionBuilder&& o) {
  if (o.labels_.empty()) return;
  GLASSGEN_CHECK(labels_.empty() || o.labels_.front() > labels_.back());
  const uint32_t base = static_cast<uint32_t>(keys_.size());
  labels_.insert(labels_.end(), o.labels_.begin(), o.labels_.end());
  sites_.insert(sites_.end(), o.sites_.begin(), o.sites_.end());
  index_.insert(index_.end(), o.index_.begin(), o.index_.end());
  for (size_t c = 1; c < o.begin_.size(); ++c) begin_.push_back(base + o.begin_[c]);
  keys_.insert(keys_.end(), o.keys_.begin(), o.keys_.end());
  pos_.insert(pos_.end(), o.pos_.begin(), o.pos_.end());
  across_.insert(across_.end(), o.across_.begin(), o.across_.end());
  o = SubdivisionBuilder();
}

void SubdivisionBuilder::Append(std::vector<SubdivisionBuilder>&& parts) {
  size_t cells = labels_.size(), corners = keys_.size();
  for (const SubdivisionBuilder& p : parts) cells += p.labels_.size(), corners += p.keys_.size();
  labels_.reserve(cells), sites_.reserve(cells), index_.reserve(cells), begin_.reserve(cells + 1);
  keys_.reserve(corners), pos_.reserve(corners), across_.reserve(corners);
  for (SubdivisionBuilder& p : parts) Append(std::move(p));
  parts.clear();
}

namespace {


// Label -> builder cell: a dense table when the labels are dense (the
// lattice), else binary search.
class LabelIndex {
 public:
  explicit LabelIndex(const std::vector<int64_t>& labels) : labels_(labels) {
    if (labels.empty()) return;
    lo_ = labels.front();
    const int64_t span = labels.back() - lo_ + 1;
    if (span <= 8 * static_cast<int64_t>(labels.size()) + 1024) {
      dense_.assign(static_cast<size_t>(span), -1);
      for (size_t c = 0; c < labels.size(); ++c) dense_[static_cast<size_t>(labels[c] - lo_)] = static_cast<int>(c);
    }
  }
  int Find(int64_t label) const {
    if (labels_.empty() || label < lo_ || label > labels_.back()) return -1;
    if (!dense_.empty()) return dense_[static_cast<size_t>(label - lo_)];
    auto it = std::lower_bound(labels_.begin(), labels_.end(), label);
    return it != labels_.end() && *it == label ? static_cast<int>(it - labels_.begin()) : -1;
  }

 private:
  const std::vector<int64_t>& labels_;
  int64_t lo_ = 0;
  std::vector<int> dense_;
};

}  // namespace

namespace detail {

// Provisional vertex ids: equal keys, one id, numbered in first-use order.
// A vertex is found in the ring of an earlier cell its key names (the cells
// that meet there), so no global table is needed; keys naming no earlier
// holder (outline corners, cells that are not in their vertex's key) go
// through a small hash map.
std::vector<int> DedupByKey(const std::vector<int64_t>& labels, const std::vector<uint32_t>& begin,
                            const std::vector<VertexKey>& keys, const LabelIndex& index,
                            std::vector<size_t>* first_corner) {
  std::vector<int> vid(keys.size(), -1);
  std::unordered_map<VertexKey, int, VertexKeyHash> loose;
  auto holder = [&](const VertexKey& key, int64_t own) -> int {
    for (int64_t l : {key.a, key.b, key.c}) {
      if (l < 0 || l >= own) continue;
      const int d = index.Find(l);
      if (d < 0) continue;
      for (uint32_t q = begin[static_cast<size_t>(d)]; q < begin[static_cast<size_t>(d) + 1]; ++q)
        if (keys[q] == key) return vid[q];
    }
    return -1;
  };
  for (size_t c = 0; c < labels.size(); ++c) {
    const int64_t own = labels[c];
    for (uint32_t q = begin[c]; q < begin[c + 1]; ++q) {
      const VertexKey& key = keys[q];
      int v = holder(key, own);
      const bool member = key.a == own || key.b == own || key.c == own;
      if (v < 0 && (!member || !loose.empty())) {
        auto it = loose.find(key);
        if (it != loose.end()) v = it->second;
      }
      if (v < 0) {
        v = static_cast<int>(first_corner->size());
        first_corner->push_back(q);
        if (!member) loose.emplace(key, v);
      }
      vid[q] = v;
    }
  }
  return vid;
}


}  // namespace detail

Subdivision SubdivisionBuilder::Finish(const SubdivisionOptions& opt) && {
  const LabelIndex lookup(labels_);
  std::vector<size_t> first_corner;
  std::vector<int> vid = detail::DedupByKey(labels_, begin_, keys_, lookup, &first_corner);
  Release(keys_);  // the keys have done their work: free them before the next arrays
  Subdivision s;
  s.vertices.resize(first_corner.size());
  for (size_t v = 0; v < s.vertices.size(); ++v) s.vertices[v] = pos_[first_corner[v]];
  Release(pos_), Release(first_corner);
  s.ring.assign(vid.begin(), vid.end());
  Release(vid);
  s.across.reserve(across_.size());
  for (int64_t l : across_) {
    const int d = l < 0 ? -1 : lookup.Find(l);
    s.across.push_back(d < 0 ? kBorder : d);
  }
  Release(across_);
  s.ring_begin.assign(begin_.begin(), begin_.end());
  s.sites.reserve(sites_.size());
  for (Vec2 p : sites_) s.sites.push_back({p.x * opt.to_mm.x, p.y * opt.to_mm.y});
  s.index = std::move(index_);
  *this = {};
  FinishRings(s, opt);
  return s;
}

}  // namespace glassgen
