#include "photo/placement.h"

#include <algorithm>
#include <cmath>

#include "cells/delaunay.h"
#include "util/error.h"
#include "util/hash.h"

namespace glassgen {
namespace {

// x-range [lo, hi] of a convex polygon's chord at height y (empty: lo > hi).
void Chord(const Polygon& poly, double y, double* lo, double* hi) {
  *lo = INFINITY, *hi = -INFINITY;
  const size_t n = poly.size();
  for (size_t k = 0; k < n; ++k) {
    const Vec2 a = poly[k], b = poly[(k + 1) % n];
    if ((a.y <= y && y <= b.y) || (b.y <= y && y <= a.y)) {
      const double x0 = a.y == b.y ? std::min(a.x, b.x) : a.x + (y - a.y) / (b.y - a.y) * (b.x - a.x);
      const double x1 = a.y == b.y ? std::max(a.x, b.x) : x0;
      *lo = std::min(*lo, x0), *hi = std::max(*hi, x1);
    }
  }
}

// Per raster row, the columns whose centres lie inside the outline.
struct RowSpans {
  std::vector<int> c0, c1;  // [c0, c1)
  RowSpans(const LabImage& img, const Polygon& outline) : c0(static_cast<size_t>(img.h)), c1(static_cast<size_t>(img.h)) {
    for (int r = 0; r < img.h; ++r) {
      double lo, hi;
      Chord(outline, img.Y(r), &lo, &hi);
      c0[static_cast<size_t>(r)] = std::max(0, static_cast<int>(std::ceil(lo / img.sx - 0.5)));
      c1[static_cast<size_t>(r)] = std::min(img.w, static_cast<int>(std::floor(hi / img.sx - 0.5)) + 1);
    }
  }
};

// Edge strength in [0, 1] per pixel: the gradient magnitude of L* after a
// small blur, over its 90th percentile, clamped, blurred again so that
// boundaries feel it a few pixels away. Its gradient pulls piece
// boundaries onto the picture's edges, weak ones too (the flat-colour error
// alone leaves low-contrast edges to chance).
std::vector<float> EdgeMap(const LabImage& img) {
  const int w = img.w, h = img.h;
  std::vector<float> L(static_cast<size_t>(w) * h), tmp(L.size()), g(L.size());
  for (size_t k = 0; k < L.size(); ++k) L[k] = img.lab[k * 3];
  auto blur = [&](std::vector<float>& a) {  // [1 2 1]/4 twice per axis
    for (int pass = 0; pass < 2; ++pass) {
      for (int r = 0; r < h; ++r)
        for (int c = 0; c < w; ++c) {
          const size_t k = static_cast<size_t>(r) * w + c;
          tmp[k] = 0.25f * (a[k - (c > 0)] + 2 * a[k] + a[k + (c < w - 1)]);
        }
      for (int r = 0; r < h; ++r)
        for (int c = 0; c < w; ++c) {
          const size_t k = static_cast<size_t>(r) * w + c;
          a[k] = 0.25f * (tmp[k - (r > 0 ? w : 0)] + 2 * tmp[k] + tmp[k + (r < h - 1 ? w : 0)]);
        }
    }
  };
  blur(L);
  for (int r = 0; r < h; ++r)
    for (int c = 0; c < w; ++c) {
      const size_t k = static_cast<size_t>(r) * w + c;
      const float gx = L[k + (c < w - 1)] - L[k - (c > 0)], gy = L[k + (r < h - 1 ? w : 0)] - L[k - (r > 0 ? w : 0)];
      g[k] = std::sqrt(gx * gx + gy * gy);
    }
  std::vector<float> sorted = g;
  const size_t q = sorted.size() * 9 / 10;
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<long>(q), sorted.end());
  const float scale = sorted.empty() || sorted[q] <= 0 ? 1.0f : 1.0f / sorted[q];
  for (float& v : g) v = std::min(1.0f, v * scale);
  blur(g);
  return g;
}

// Bilinear sample of a scalar raster in img's frame and its gradient (per mm).
float SampleScalar(const LabImage& img, const std::vector<float>& a, Vec2 p, Vec2* grad) {
  const double u = std::clamp(p.x / img.sx - 0.5, 0.0, img.w - 1.0), v = std::clamp((img.box_h - p.y) / img.sy - 0.5, 0.0, img.h - 1.0);
  const int c0 = std::min(static_cast<int>(u), img.w - 1), r0 = std::min(static_cast<int>(v), img.h - 1);
  const int c1 = std::min(c0 + 1, img.w - 1), r1 = std::min(r0 + 1, img.h - 1);
  const double fu = u - c0, fv = v - r0;
  auto at = [&](int c, int r) { return static_cast<double>(a[static_cast<size_t>(r) * img.w + c]); };
  const double A = at(c0, r0), B = at(c1, r0), C = at(c0, r1), D = at(c1, r1);
  const double top = A + fu * (B - A), bot = C + fu * (D - C);
  // d/du and d/dv of the bilinear patch; v runs down, y up.
  const double du = (B - A) * (1 - fv) + (D - C) * fv, dv = bot - top;
  *grad = {du / img.sx, -dv / img.sy};
  return static_cast<float>(top + fv * (bot - top));
}

// The nearest point of a convex CCW polygon to p (p itself when inside).
Vec2 ProjectInto(const Polygon& poly, Vec2 p) {
  if (ContainsConvex(poly, p)) return p;
  Vec2 best = poly[0];
  double bd = INFINITY;
  for (size_t k = 0; k < poly.size(); ++k) {
    const Vec2 a = poly[k], e = poly[(k + 1) % poly.size()] - a;
    const double l2 = Dot(e, e);
    const double t = l2 > 0 ? std::clamp(Dot(p - a, e) / l2, 0.0, 1.0) : 0.0;
    const Vec2 q = a + t * e;
    const double d = Dot(p - q, p - q);
    if (d < bd) bd = d, best = q;
  }
  return best;
}

// Labels every raster pixel inside the outline with its nearest site and
// accumulates per-site sums of colour and squared colour.
void Accumulate(const LabImage& img, const RowSpans& spans, const SiteDelaunay& dt, FlatFit& fit,
                std::vector<double>& sumsq, std::vector<int>* labels = nullptr) {
  if (labels) labels->assign(static_cast<size_t>(img.w) * img.h, -1);
  const size_t n = dt.size();
  fit.mean.assign(n, {0, 0, 0});
  fit.count.assign(n, 0);
  sumsq.assign(n, 0);
  int hint = 0, row_hint = 0;
  for (int r = 0; r < img.h; ++r) {
    const int c0 = spans.c0[static_cast<size_t>(r)], c1 = spans.c1[static_cast<size_t>(r)];
    if (c0 >= c1) continue;
    const double y = img.Y(r);
    hint = row_hint;
    for (int c = c0; c < c1; ++c) {
      hint = dt.Nearest({img.X(c), y}, hint);
      if (c == c0) row_hint = hint;
      if (labels) (*labels)[static_cast<size_t>(r) * img.w + c] = hint;
      const float* p = img.At(c, r);
      auto& m = fit.mean[static_cast<size_t>(hint)];
      m[0] += p[0], m[1] += p[1], m[2] += p[2];
      sumsq[static_cast<size_t>(hint)] += double(p[0]) * p[0] + double(p[1]) * p[1] + double(p[2]) * p[2];
      fit.count[static_cast<size_t>(hint)] += 1;
    }
  }
  fit.error = 0;
  fit.cell_error.assign(n, 0);
  for (size_t i = 0; i < n; ++i) {
    auto& m = fit.mean[i];
    const double k = fit.count[i];
    if (k > 0) {
      fit.cell_error[i] = std::max(0.0, sumsq[i] - (m[0] * m[0] + m[1] * m[1] + m[2] * m[2]) / k);
      fit.error += fit.cell_error[i];
      for (double& v : m) v /= k;
    } else {
      // A cell between pixel centres: its colour is the picture at its site.
      float s[3];
      img.Sample(dt.sites()[i].x, dt.sites()[i].y, s);
      m = {s[0], s[1], s[2]};
    }
  }
}

// dE/dp for every site: the edge integral of (f_i - f_j)(x - p_i)/|p_j - p_i|.
void Gradient(const LabImage& img, const std::vector<float>& edge, double edge_weight, const Polygon& outline,
              const SiteDelaunay& dt, const FlatFit& fit, std::vector<Vec2>& grad) {
  const auto& s = dt.sites();
  grad.assign(s.size(), {0, 0});
  const double step = std::min(img.sx, img.sy);
  dt.VoronoiEdges(outline, [&](int i, int j, Vec2 a, Vec2 b) {
    const auto &ci = fit.mean[static_cast<size_t>(i)], &cj = fit.mean[static_cast<size_t>(j)];
    const Vec2 pi = s[static_cast<size_t>(i)], pj = s[static_cast<size_t>(j)];
    const double dist = Length(pj - pi);
    const double len = Length(b - a);
    const int m = std::max(1, static_cast<int>(std::ceil(len / step)));
    const double ds = len / m;
    const Vec2 nrm = (1 / dist) * (pj - pi);
    Vec2 gi{0, 0}, gj{0, 0};
    for (int k = 0; k < m; ++k) {
      const Vec2 x = a + ((k + 0.5) / m) * (b - a);
      float I[3];
      img.Sample(x.x, x.y, I);
      double fi = 0, fj = 0;
      for (int c = 0; c < 3; ++c) {
        fi += (I[c] - ci[c]) * (I[c] - ci[c]);
        fj += (I[c] - cj[c]) * (I[c] - cj[c]);
      }
      // Moving the edge along nrm gains edge strength at rate dot(grad g, nrm).
      Vec2 dg{0, 0};
      if (edge_weight > 0) SampleScalar(img, edge, x, &dg);
      const double w = (fi - fj - edge_weight * Dot(dg, nrm)) * ds / dist;
      gi = gi + w * (x - pi);
      gj = gj + (-w) * (x - pj);
    }
    grad[static_cast<size_t>(i)] = grad[static_cast<size_t>(i)] + gi;
    grad[static_cast<size_t>(j)] = grad[static_cast<size_t>(j)] + gj;
  });
}

Vec2 Circumcentre(Vec2 a, Vec2 b, Vec2 c) {
  const Vec2 u = b - a, w = c - a;
  const double d = 2 * Cross(u, w);
  const double u2 = Dot(u, u), w2 = Dot(w, w);
  return a + Vec2{(w.y * u2 - u.y * w2) / d, (u.x * w2 - w.x * u2) / d};
}

// The least-norm step that lengthens each short Voronoi edge (inside
// `inner`) to `min_edge`: the edge of i, j runs between the circumcentres
// of (i, j, a) and (i, j, b); its gradient in the 8 coordinates is taken by
// central differences.
void LengthenShortEdges(const SiteDelaunay& dt, double min_edge, const Polygon& inner, std::vector<Vec2>& sites) {
  std::vector<Vec2> push(sites.size(), {0, 0});
  dt.EdgeQuads([&](int i, int j, int a, int b) {
    const int id[4] = {i, j, a, b};
    Vec2 p[4];
    for (int k = 0; k < 4; ++k) p[k] = sites[size_t(id[k])];
    auto len = [&]() { return Length(Circumcentre(p[0], p[1], p[2]) - Circumcentre(p[0], p[1], p[3])); };
    const Vec2 c1 = Circumcentre(p[0], p[1], p[2]), c2 = Circumcentre(p[0], p[1], p[3]);
    const double l0 = Length(c1 - c2);
    if (!(l0 < min_edge) || !ContainsConvex(inner, 0.5 * (c1 + c2))) return;
    const double h = 1e-6 * Length(p[1] - p[0]);
    Vec2 g[4];
    double g2 = 0;
    for (int k = 0; k < 4; ++k) {
      for (int axis = 0; axis < 2; ++axis) {
        double& x = axis ? p[k].y : p[k].x;
        const double keep = x;
        x = keep + h;
        const double up = len();
        x = keep - h;
        const double down = len();
        x = keep;
        (axis ? g[k].y : g[k].x) = (up - down) / (2 * h);
      }
      g2 += Dot(g[k], g[k]);
    }
    if (!(g2 > 0)) return;
    const double t = (min_edge - l0) / g2;
    for (int k = 0; k < 4; ++k) push[size_t(id[k])] = push[size_t(id[k])] + t * g[k];
  });
  for (size_t k = 0; k < sites.size(); ++k) sites[k] = sites[k] + push[k];
}

// Pushes Delaunay neighbours closer than `spacing` apart (half each) and
// keeps every site inside `inside`.
void Project(const SiteDelaunay& dt, double spacing, const Polygon& inside, std::vector<Vec2>& sites) {
  if (spacing > 0) {
    std::vector<Vec2> push(sites.size(), {0, 0});
    for (size_t i = 0; i < sites.size(); ++i)
      for (const int* q = dt.NeighborsBegin(static_cast<int>(i)); q != dt.NeighborsEnd(static_cast<int>(i)); ++q) {
        const Vec2 d = sites[i] - sites[static_cast<size_t>(*q)];
        const double l = Length(d);
        if (l < spacing && l > 0) push[i] = push[i] + (0.5 * (spacing - l) / l) * d;
      }
    for (size_t i = 0; i < sites.size(); ++i) sites[i] = sites[i] + push[i];
  }
  for (Vec2& p : sites) p = ProjectInto(inside, p);
}

// Moves up to `max_moves` sites from where they explain least to where the
// error is largest, keeping the count: the site whose merge into its best
// Delaunay neighbour costs least (n_i n_j / (n_i + n_j) |c_i - c_j|^2) is
// taken out and splits the cell of largest error, as a 2-means step of that
// cell's pixels (those above its mean error against the rest); measured, this
// step gives most of the gain in edge recall.
int SplitMerge(const LabImage& img, const SiteDelaunay& dt, const FlatFit& fit, const std::vector<int>& labels,
               int max_moves, double min_spacing, std::vector<Vec2>& sites, std::vector<Vec2>& m1,
               std::vector<Vec2>& m2) {
  const size_t n = sites.size();
  std::vector<double> merge_cost(n, INFINITY);
  for (size_t i = 0; i < n; ++i)
    for (const int* q = dt.NeighborsBegin(static_cast<int>(i)); q != dt.NeighborsEnd(static_cast<int>(i)); ++q) {
      const size_t j = static_cast<size_t>(*q);
      const double ni = fit.count[i], nj = fit.count[j];
      double d2 = 0;
      for (int c = 0; c < 3; ++c) d2 += (fit.mean[i][c] - fit.mean[j][c]) * (fit.mean[i][c] - fit.mean[j][c]);
      merge_cost[i] = std::min(merge_cost[i], ni + nj > 0 ? ni * nj / (ni + nj) * d2 : 0.0);
    }
  std::vector<int> by_cost(n), by_error(n);
  for (size_t i = 0; i < n; ++i) by_cost[i] = by_error[i] = static_cast<int>(i);
  std::stable_sort(by_cost.begin(), by_cost.end(), [&](int a, int b) { return merge_cost[size_t(a)] < merge_cost[size_t(b)]; });
  std::stable_sort(by_error.begin(), by_error.end(), [&](int a, int b) { return fit.cell_error[size_t(a)] > fit.cell_error[size_t(b)]; });
  std::vector<char> busy(n, 0);
  std::vector<std::pair<int, int>> moves;  // (taken, split)
  size_t ke = 0;
  for (size_t kc = 0; kc < n && static_cast<int>(moves.size()) < max_moves; ++kc) {
    const int a = by_cost[kc];
    if (busy[size_t(a)]) continue;
    while (ke < n && busy[size_t(by_error[ke])]) ++ke;
    if (ke >= n) break;
    const int b = by_error[ke];
    // Splitting removes roughly half of a cell's error.
    if (!(0.5 * fit.cell_error[size_t(b)] > merge_cost[size_t(a)]) || a == b) break;
    busy[size_t(a)] = busy[size_t(b)] = 1;
    for (int s : {a, b})
      for (const int* q = dt.NeighborsBegin(s); q != dt.NeighborsEnd(s); ++q) busy[size_t(*q)] = 1;
    moves.push_back({a, b});
  }
  if (moves.empty()) return 0;
  std::vector<int> slot(n, -1);
  for (size_t k = 0; k < moves.size(); ++k) slot[size_t(moves[k].second)] = static_cast<int>(k);
  struct Acc { double hx = 0, hy = 0, hn = 0, lx = 0, ly = 0, ln = 0; };
  std::vector<Acc> acc(moves.size());
  for (int r = 0; r < img.h; ++r)
    for (int c = 0; c < img.w; ++c) {
      const int l = labels[static_cast<size_t>(r) * img.w + c];
      if (l < 0 || slot[size_t(l)] < 0) continue;
      const float* p = img.At(c, r);
      double e = 0;
      for (int k = 0; k < 3; ++k) e += (p[k] - fit.mean[size_t(l)][k]) * (p[k] - fit.mean[size_t(l)][k]);
      Acc& A = acc[size_t(slot[size_t(l)])];
      if (e * fit.count[size_t(l)] > fit.cell_error[size_t(l)]) A.hx += img.X(c), A.hy += img.Y(r), A.hn += 1;
      else A.lx += img.X(c), A.ly += img.Y(r), A.ln += 1;
    }
  int done = 0;
  for (size_t k = 0; k < moves.size(); ++k) {
    const Acc& A = acc[k];
    if (A.hn < 4 || A.ln < 4) continue;
    const Vec2 hi{A.hx / A.hn, A.hy / A.hn}, lo{A.lx / A.ln, A.ly / A.ln};
    if (Length(hi - lo) < 0.5 * min_spacing) continue;
    const auto [a, b] = moves[k];
    sites[size_t(a)] = hi, sites[size_t(b)] = lo;
    m1[size_t(a)] = m1[size_t(b)] = m2[size_t(a)] = m2[size_t(b)] = {0, 0};
    ++done;
  }
  return done;
}

// Distinct sites for CGAL: a site landing exactly on another moves by a hair.
void Separate(std::vector<Vec2>& sites, double hair) {
  std::vector<size_t> order(sites.size());
  for (size_t k = 0; k < order.size(); ++k) order[k] = k;
  auto less = [&](size_t a, size_t b) {
    return sites[a].x != sites[b].x ? sites[a].x < sites[b].x : sites[a].y < sites[b].y;
  };
  for (int round = 0; round < 8; ++round) {
    std::sort(order.begin(), order.end(), less);
    bool moved = false;
    for (size_t k = 1; k < order.size(); ++k)
      if (sites[order[k]] == sites[order[k - 1]]) sites[order[k]].x += hair * (1 + k % 7), moved = true;
    if (!moved) return;
  }
}

}  // namespace

std::vector<Vec2> InitialSites(const Polygon& outline, int n, double margin, uint64_t seed) {
  Polygon inside = margin > 0 ? InsetConvex(outline, margin) : outline;
  if (inside.size() < 3 || !(SignedArea(inside) > 0)) inside = outline;
  double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
  for (Vec2 v : inside) x0 = std::min(x0, v.x), x1 = std::max(x1, v.x), y0 = std::min(y0, v.y), y1 = std::max(y1, v.y);
  // R2 (Roberts 2018): the plastic number's powers give the best-spread 2-D sequence.
  const double g = 1.32471795724474602596, a1 = 1 / g, a2 = 1 / (g * g);
  auto h = HashLattice(static_cast<int64_t>(seed), 0, 0x9407051ull, 3);
  double u = UnitFromBits(h[0]), v = UnitFromBits(h[1]);
  std::vector<Vec2> out;
  out.reserve(static_cast<size_t>(n));
  for (long k = 0; static_cast<int>(out.size()) < n && k < 1000L * n + 1000; ++k) {
    u += a1, v += a2;
    u -= std::floor(u), v -= std::floor(v);
    const Vec2 p{x0 + u * (x1 - x0), y0 + v * (y1 - y0)};
    if (ContainsConvex(inside, p)) out.push_back(p);
  }
  GLASSGEN_CHECK(static_cast<int>(out.size()) == n);
  return out;
}

FlatFit FitFlatColors(const LabImage& img, const Polygon& outline, const std::vector<Vec2>& sites) {
  SiteDelaunay dt(sites, outline);
  RowSpans spans(img, outline);
  FlatFit fit;
  std::vector<double> sumsq;
  Accumulate(img, spans, dt, fit, sumsq);
  return fit;
}

std::vector<Vec2> PlaceSites(const LabImage& full, const Polygon& outline, const PlacementOptions& o,
                             PlacementStats* stats) {
  const double area = SignedArea(outline);
  const double spacing = std::sqrt(area / std::max(1, o.pieces));
  std::vector<Vec2> sites = InitialSites(outline, o.pieces, o.border_margin, o.seed);
  Polygon inside = o.border_margin > 0 ? InsetConvex(outline, o.border_margin) : outline;
  if (inside.size() < 3 || !(SignedArea(inside) > 0)) inside = outline;
  // Pyramid: coarser levels while a piece still covers >= 32 pixels.
  std::vector<LabImage> levels{full};
  while (levels.back().w >= 4 && levels.back().h >= 4 &&
         static_cast<double>(levels.back().w) * levels.back().h / 4 >= 32.0 * o.pieces)
    levels.push_back(Downsample(levels.back()));
  const int nlev = static_cast<int>(levels.size());
  std::vector<Vec2> grad, m1(sites.size(), {0, 0}), m2(sites.size(), {0, 0});
  FlatFit fit;
  std::vector<double> sumsq;
  std::vector<int> labels;
  const double b1 = 0.9, b2 = 0.999;
  int t = 0;
  const int total = std::max(0, o.iterations);
  double first_error = -1;
  for (int lev = nlev - 1; lev >= 0; --lev) {
    const LabImage& img = levels[static_cast<size_t>(lev)];
    RowSpans spans(img, outline);
    const std::vector<float> edge = o.edge_weight > 0 ? EdgeMap(img) : std::vector<float>{};
    const int iters = lev == 0 ? total - t : total / nlev;
    for (int it = 0; it < iters; ++it, ++t) {
      Separate(sites, 1e-9 * spacing);
      SiteDelaunay dt(sites, outline);
      // Every 5th step over the first 70%: up to 5% of the sites move.
      const bool split = t % 5 == 2 && t < total * 7 / 10;
      Accumulate(img, spans, dt, fit, sumsq, split ? &labels : nullptr);
      if (split && SplitMerge(img, dt, fit, labels, std::max(1, o.pieces / 20), o.min_spacing, sites, m1, m2) > 0) {
        Project(dt, o.min_spacing, inside, sites);
        continue;
      }
      if (first_error < 0) first_error = fit.error / (static_cast<double>(img.w) * img.h);
      // The edge term in error units: mean squared error per pixel times a pixel's width.
      const double ew = o.edge_weight * (fit.error / std::max(1.0, static_cast<double>(img.w) * img.h)) * img.sx;
      Gradient(img, edge, ew, outline, dt, fit, grad);
      // Adam; the step shrinks from 5% to 0.5% of the mean spacing.
      const double lr = spacing * (0.05 - 0.045 * t / std::max(1, total - 1));
      const double c1 = 1 - std::pow(b1, t + 1), c2 = 1 - std::pow(b2, t + 1);
      for (size_t i = 0; i < sites.size(); ++i) {
        m1[i] = b1 * m1[i] + (1 - b1) * grad[i];
        m2[i] = b2 * m2[i] + (1 - b2) * Vec2{grad[i].x * grad[i].x, grad[i].y * grad[i].y};
        const double sx = m1[i].x / c1 / (std::sqrt(m2[i].x / c2) + 1e-12);
        const double sy = m1[i].y / c1 / (std::sqrt(m2[i].y / c2) + 1e-12);
        sites[i] = sites[i] - lr * Vec2{sx, sy};
      }
      if (o.min_edge > 0) LengthenShortEdges(dt, o.min_edge, o.inner.empty() ? outline : o.inner, sites);
      Project(dt, o.min_spacing, inside, sites);
    }
  }
  // Settle: the constraints alone, until the last steps' pull is gone.
  for (int round = 0; round < o.settle_rounds && (o.min_edge > 0 || o.min_spacing > 0); ++round) {
    Separate(sites, 1e-9 * spacing);
    SiteDelaunay dt(sites, outline);
    if (o.min_edge > 0) LengthenShortEdges(dt, o.min_edge, o.inner.empty() ? outline : o.inner, sites);
    Project(dt, o.min_spacing, inside, sites);
  }
  Separate(sites, 1e-9 * spacing);
  if (stats) {
    FlatFit end = FitFlatColors(full, outline, sites);
    stats->error_start = first_error;
    stats->error_end = end.error / (static_cast<double>(full.w) * full.h);
    stats->iterations = t;
    stats->levels = nlev;
  }
  return sites;
}

}  // namespace glassgen
