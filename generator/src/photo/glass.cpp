#include "photo/glass.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <set>

#include "cells/delaunay.h"
#include "util/hash.h"

namespace glassgen {
namespace {

double Dist2(const Lab& a, const Lab& b) {
  return (a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]);
}

int Nearest(const std::vector<Lab>& glass, const Lab& c) {
  int best = 0;
  for (size_t g = 1; g < glass.size(); ++g)
    if (Dist2(glass[g], c) < Dist2(glass[size_t(best)], c)) best = static_cast<int>(g);
  return best;
}

// Numbers glasses by decreasing total weight and names them P1..PK.
void Renumber(Glasses& g, const std::vector<double>& weights) {
  std::vector<double> total(g.glass.size(), 0);
  for (size_t p = 0; p < g.of_piece.size(); ++p) total[size_t(g.of_piece[p])] += weights.empty() ? 1 : weights[p];
  std::vector<int> order(g.glass.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return total[size_t(a)] > total[size_t(b)]; });
  std::vector<int> rank(order.size());
  Glasses out;
  for (size_t r = 0; r < order.size(); ++r) {
    if (total[size_t(order[r])] <= 0) continue;  // an empty cluster is no glass
    rank[size_t(order[r])] = static_cast<int>(out.glass.size());
    out.glass.push_back(g.glass[size_t(order[r])]);
    out.code.push_back("P" + std::to_string(out.glass.size()));
  }
  for (int p : g.of_piece) out.of_piece.push_back(rank[size_t(p)]);
  g = std::move(out);
}

}  // namespace

uint32_t LabToSrgb(const Lab& lab) {
  auto rgb = LabToLinear(lab);
  return PackSrgb(std::clamp(rgb[0], 0.0, 1.0), std::clamp(rgb[1], 0.0, 1.0), std::clamp(rgb[2], 0.0, 1.0));
}

Lab SrgbToLab(uint32_t srgb) {
  double c[3];
  UnpackLinear(srgb, c);
  auto lab = LinearToLab({static_cast<float>(c[0]), static_cast<float>(c[1]), static_cast<float>(c[2])});
  return {lab[0], lab[1], lab[2]};
}

std::vector<Lab> PieceMeans(const Photo& photo, const PhotoFrame& fr, const Layout& layout) {
  const Subdivision& sub = layout.subdivision;
  const size_t n = static_cast<size_t>(sub.cell_count());
  const Outline& outline = layout.outline;
  std::vector<Lab> sum(n, {0, 0, 0});
  std::vector<double> count(n, 0);
  if (n == 0) return sum;
  // Cells are the sites' Voronoi cells in the window: a pixel centre's
  // nearest site names its cell (sites without a cell here are never nearest).
  const SiteDelaunay dt(sub.sites, outline.polygon);
  int hint = 0;
  for (int v = 0; v < photo.height; ++v) {
    const double y = (v + 0.5 - fr.v0) / fr.vy;
    for (int u = 0; u < photo.width; ++u) {
      const Vec2 p{(u + 0.5 - fr.u0) / fr.ux, y};
      if (!ContainsConvex(outline.polygon, p)) continue;
      hint = dt.Nearest(p, hint);
      auto lab = LinearToLab(photo.At(u, v));
      for (int k = 0; k < 3; ++k) sum[size_t(hint)][k] += lab[k];
      count[size_t(hint)] += 1;
    }
  }
  for (size_t c = 0; c < n; ++c) {
    if (count[c] > 0) {
      for (double& s : sum[c]) s /= count[c];
      continue;
    }
    // No pixel centre inside (a piece smaller than a pixel, or contain's padding).
    Vec2 m{0, 0};
    const Polygon poly = sub.cell(static_cast<int>(c)).polygon();
    for (Vec2 q : poly) m = m + (1.0 / static_cast<double>(poly.size())) * q;
    const double u = std::clamp(fr.U(m.x), 0.0, photo.width - 1e-9), v = std::clamp(fr.V(m.y), 0.0, photo.height - 1e-9);
    const bool outside = fr.U(m.x) < 0 || fr.U(m.x) > photo.width || fr.V(m.y) < 0 || fr.V(m.y) > photo.height;
    auto lab = LinearToLab(outside ? std::array<float, 3>{1, 1, 1} : photo.At(static_cast<int>(u), static_cast<int>(v)));
    sum[c] = {lab[0], lab[1], lab[2]};
  }
  return sum;
}

Glasses OwnGlasses(const std::vector<Lab>& means) {
  Glasses g;
  g.glass = means;
  for (size_t p = 0; p < means.size(); ++p) {
    g.code.push_back("P" + std::to_string(p + 1));
    g.of_piece.push_back(static_cast<int>(p));
  }
  return g;
}

Glasses QuantizeKMeans(const std::vector<Lab>& means, const std::vector<double>& w, int k, uint64_t seed) {
  Glasses g;
  const size_t n = means.size();
  if (n == 0) return g;
  k = std::max(1, std::min<int>(k, static_cast<int>(n)));
  // k-means++ with draws from the seed's hash stream.
  std::vector<double> d2(n, INFINITY);
  auto draw = [&](int round) { return UnitFromBits(HashLattice(static_cast<int64_t>(seed), round, 0x6C61737365ull, 9)[0]); };
  g.glass.push_back(means[std::min(n - 1, static_cast<size_t>(draw(0) * n))]);
  for (int c = 1; c < k; ++c) {
    double total = 0;
    for (size_t p = 0; p < n; ++p) total += w[p] * (d2[p] = std::min(d2[p], Dist2(means[p], g.glass.back())));
    if (!(total > 0)) break;  // fewer distinct colours than glasses
    double pick = draw(c) * total;
    size_t p = 0;
    for (; p + 1 < n && (pick -= w[p] * d2[p]) > 0; ++p) {}
    g.glass.push_back(means[p]);
  }
  g.of_piece.assign(n, 0);
  for (int round = 0; round < 100; ++round) {
    bool changed = false;
    for (size_t p = 0; p < n; ++p) {
      const int best = Nearest(g.glass, means[p]);
      changed |= best != g.of_piece[p] || round == 0;
      g.of_piece[p] = best;
    }
    if (!changed) break;
    std::vector<Lab> sum(g.glass.size(), {0, 0, 0});
    std::vector<double> wsum(g.glass.size(), 0);
    for (size_t p = 0; p < n; ++p) {
      for (int c = 0; c < 3; ++c) sum[size_t(g.of_piece[p])][c] += w[p] * means[p][c];
      wsum[size_t(g.of_piece[p])] += w[p];
    }
    for (size_t c = 0; c < g.glass.size(); ++c)
      if (wsum[c] > 0)
        for (int t = 0; t < 3; ++t) g.glass[c][t] = sum[c][t] / wsum[c];
  }
  g.code.assign(g.glass.size(), "");
  Renumber(g, w);
  return g;
}

Glasses SnapToPalette(const std::vector<Lab>& means, const Palette& pal) {
  Glasses g;
  for (const PaletteEntry& e : pal.entries) {
    g.glass.push_back(SrgbToLab(e.srgb));
    g.code.push_back(e.code);
  }
  for (const Lab& m : means) g.of_piece.push_back(Nearest(g.glass, m));
  return g;
}

int MakeNeighborsDistinct(const Layout& layout, const std::vector<Lab>& means, Glasses& g) {
  int changed = 0;
  if (g.glass.size() < 2) return 0;
  for (size_t id = 0; id < static_cast<size_t>(layout.subdivision.cell_count()); ++id) {
    std::set<int> taken;
    for (int nb : layout.subdivision.cell(static_cast<int>(id)).Neighbors())
      if (static_cast<size_t>(nb) < id) taken.insert(g.of_piece[size_t(nb)]);
    int& mine = g.of_piece[id];
    if (!taken.count(mine)) continue;
    int best = -1;
    for (size_t q = 0; q < g.glass.size(); ++q)
      if (!taken.count(static_cast<int>(q)) && (best < 0 || Dist2(g.glass[q], means[id]) <
                                                              Dist2(g.glass[size_t(best)], means[id])))
        best = static_cast<int>(q);
    if (best >= 0) mine = best, ++changed;
  }
  return changed;
}

}  // namespace glassgen
