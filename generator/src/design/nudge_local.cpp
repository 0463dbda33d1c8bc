#include "design/nudge_local.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "design/cuttability.h"
#include "design/pieces.h"

namespace glassgen {
namespace nudge {
namespace {

constexpr double kMargin = 1.05;  // aim a little past each limit

// The weights of the metric |((x - p).x / ax, (x - p).y / ay)|
// (NudgeOptions::axis_scale): a lattice's diagram is taken in lattice units.
Vec2 MetricWeights(const NudgeOptions& o) {
  return {1 / (o.axis_scale.x * o.axis_scale.x), 1 / (o.axis_scale.y * o.axis_scale.y)};
}

double Metric2(Vec2 d, Vec2 w) { return w.x * d.x * d.x + w.y * d.y * d.y; }

}  // namespace

// Candidates are taken nearest first: once a bisector lies beyond the
// cell's farthest vertex (in the metric), it and every farther one leave
// the cell as it is. With `first` (the sites that bounded the cell last
// time), those come first and every other candidate is tested against the
// reach alone (no sort). `raw`: the cell before short edges are merged;
// `active`: the sites whose bisectors cut it while it was built (a cell
// changes with another site's move only through these, or when the moved
// bisector reaches one of its vertices).
LabeledPolygon NearCell(const Frame& f, const std::vector<Vec2>& sites, int c, const std::vector<int>& cand,
                        Polygon* raw, std::vector<int>* active, const std::vector<int>* first) {
  const Outline& outline = f.outline;
  const Vec2 p = sites[size_t(c)], w = MetricWeights(f.o);
  LabeledPolygon poly;
  poly.vertices.reserve(outline.polygon.size() + 8);
  poly.labels.reserve(outline.polygon.size() + 8);
  for (Vec2 v : outline.polygon) poly.vertices.push_back(v - p);
  for (size_t e = 0; e < outline.polygon.size(); ++e) poly.labels.push_back(-1 - static_cast<long long>(e));
  auto reach2 = [&] {
    double r = 0;
    for (Vec2 v : poly.vertices) r = std::max(r, Metric2(v, w));
    return r;
  };
  double r2 = reach2();
  if (active) active->clear();
  // Clips by site j's bisector; false when it and every farther one miss the cell.
  auto clip = [&](int j) {
    const Vec2 d = sites[size_t(j)] - p;
    if (poly.vertices.empty() || Metric2(d, w) > 4 * r2 * (1 + 1e-9)) return false;
    const Vec2 n{w.x * d.x, w.y * d.y};
    const double cst = 0.5 * Dot(n, d);
    bool cuts = false;
    for (Vec2 v : poly.vertices) cuts |= Dot(n, v) - cst > 0;
    if (!cuts) return true;  // ClipHalfPlane would leave it as it is
    ClipHalfPlane(poly, n, cst, j, 0);
    if (active) active->push_back(j);
    r2 = reach2();
    return true;
  };
  if (first) {
    for (int j : *first)
      if (j != c) clip(j);
    for (int j : cand)
      if (j != c && std::find(first->begin(), first->end(), j) == first->end()) clip(j);
  } else {
    thread_local std::vector<std::pair<double, int>> order;
    order.clear();
    for (int j : cand)
      if (j != c) order.push_back({Metric2(sites[size_t(j)] - p, w), j});
    std::sort(order.begin(), order.end());
    for (const auto& dj : order)
      if (!clip(dj.second)) break;
  }
  for (Vec2& v : poly.vertices) v = v + p;
  if (raw) *raw = poly.vertices;
  // A bisector through a vertex leaves a zero-length edge: not lead.
  MergeShortEdges(poly, 1e-9 * std::max(1.0, outline.width + outline.height));
  MergeSameLabelRuns(poly);
  return poly;
}

namespace {

double Shortfall(double value, double limit) {
  return limit > 0 && value < kMargin * limit ? 1 - value / (kMargin * limit) : 0;
}

double Norm(Vec2 d) { return std::sqrt(Dot(d, d)); }  // mm-sized values: no overflow for hypot to guard

// The angle's shortfall against min_angle: atan2 only where some corner
// comes within 1e-6 of the aim (most cells have none).
double AngleShortfall(const Polygon& cut, double min_angle) {
  const double aim = kMargin * min_angle;
  if (!(aim > 0)) return 0;
  if (aim < 180) {
    const double cos_aim = std::cos(aim * (1 + 1e-6) * M_PI / 180);
    bool clear = true;
    for (size_t k = 0, n = cut.size(); k < n && clear; ++k) {
      const Vec2 u = cut[(k + n - 1) % n] - cut[k], w = cut[(k + 1) % n] - cut[k];
      clear = Dot(u, w) < cos_aim * Norm(u) * Norm(w);
    }
    if (clear) return 0;
  }
  return Shortfall(detail::MinInteriorAngle(cut), min_angle);
}

bool OnOutline(const LabeledPolygon& cell) {
  for (long long l : cell.labels)
    if (l < 0) return true;
  return false;
}

}  // namespace

double CellViolation(const Frame& f, const LabeledPolygon& cell) {
  const NudgeOptions& o = f.o;
  const bool may_vanish = o.border_may_vanish && (cell.vertices.size() < 3 || OnOutline(cell));
  if (cell.vertices.size() < 3) return may_vanish ? 0 : 3;  // a vanished cell: as bad as it gets
  thread_local std::vector<double> dist;
  dist.resize(cell.vertices.size());
  const double joint = JointAllowance(o.pieces);
  for (size_t e = 0; e < dist.size(); ++e) dist[e] = cell.labels[e] >= 0 ? joint : 0;
  const Polygon cut = InsetPiece(cell.vertices, dist, f.outline.polygon, BorderAllowance(o.pieces));
  const double area = cut.size() >= 3 ? SignedArea(cut) : 0;
  const double width = detail::CaliperWidth(cut);
  double v = Shortfall(area, o.cut.min_piece) + Shortfall(width, o.cut.min_width);
  if (cut.size() >= 3) v += AngleShortfall(cut, o.cut.min_angle);
  // Little glass under the border came may as well go: the cheaper way out.
  if (may_vanish && v > 0 && o.cut.min_width > 0) v = std::min(v, 2 * width / (kMargin * o.cut.min_width));
  const size_t n = cell.vertices.size();
  for (size_t e = 0; e < n; ++e) {
    if (cell.labels[e] < 0) continue;
    Vec2 a = cell.vertices[e], b = cell.vertices[(e + 1) % n];
    const double full = Norm(b - a);
    if (!ClipSegmentConvex(a, b, f.inner)) continue;
    const double len = Norm(b - a);
    const double s = Shortfall(len, o.cut.min_edge);
    // An edge the border came shortens may also vanish under it.
    v += 0.5 * (len < full * (1 - 1e-9) ? std::min(s, len / (kMargin * o.cut.min_edge)) : s);
  }
  return v;
}

Polygon InnerOutline(const Outline& outline, const NudgeOptions& o) {
  Polygon inner = o.pieces.border_came > 0 ? InsetConvex(outline.polygon, o.pieces.border_came / 2) : outline.polygon;
  return inner.size() >= 3 ? inner : outline.polygon;
}

Hood::Hood(const Frame& f, std::vector<int> cells, std::vector<int> cand)
    : f_(f), cells_(std::move(cells)), cand_(std::move(cand)), kept_(cells_.size()) {}

LabeledPolygon Hood::Build(const std::vector<Vec2>& sites, size_t i, Polygon* raw, std::vector<int>* active) const {
  const Cell& k = kept_[i];
  return NearCell(f_, sites, cells_[i], cand_, raw, active, k.done ? &k.active : nullptr);
}

double Hood::Refresh(const std::vector<Vec2>& sites) {
  thread_local std::vector<int> active;
  total_ = 0;
  for (size_t i = 0; i < cells_.size(); ++i) {
    Cell& k = kept_[i];
    const LabeledPolygon cell = Build(sites, i, &k.raw, &active);
    k.active.swap(active);
    k.done = true;
    total_ += k.value = CellViolation(f_, cell);
  }
  return total_;
}

// A cell is the outline cut by the bisectors in `active`; every other
// bisector leaves all its vertices strictly inside. So a site outside
// `active` changes the cell only when its new bisector reaches a vertex
// (the margin covers the rounding of the vertices); a vanished cell may
// come back with any move.
bool Hood::Touches(const std::vector<Vec2>& sites, size_t i, int m, Vec2 to) const {
  const int c = cells_[i];
  const Cell& k = kept_[i];
  if (c == m || k.raw.size() < 3) return true;
  if (std::find(k.active.begin(), k.active.end(), m) != k.active.end()) return true;
  const Vec2 p = sites[size_t(c)], w = MetricWeights(f_.o), d = to - p, n{w.x * d.x, w.y * d.y};
  const double cst = 0.5 * Dot(n, d) * (1 - 1e-9);
  for (Vec2 v : k.raw)
    if (Dot(n, v - p) >= cst) return true;
  return false;
}

double Hood::With(std::vector<Vec2>& sites, int m, Vec2 to) const {
  const Vec2 keep = sites[size_t(m)];
  double v = 0;
  for (size_t i = 0; i < cells_.size(); ++i) {
    if (!Touches(sites, i, m, to)) {
      v += kept_[i].value;
      continue;
    }
    sites[size_t(m)] = to;
    v += CellViolation(f_, Build(sites, i, nullptr, nullptr));
    sites[size_t(m)] = keep;
  }
  return v;
}

}  // namespace nudge
}  // namespace glassgen
