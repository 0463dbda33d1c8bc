// The glass stage (glass.h): assignment and grain.
#include "glass/glass.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>

#include "geom/geometry.h"

namespace glassgen {

namespace {

// The major axis of the polygon of n vertices at(0..n-1).
template <class At>
double MajorAxis(int n, const At& at) {
  // Area moments about the first vertex (well conditioned far from the origin).
  const Vec2 o = n > 0 ? at(0) : Vec2{0, 0};
  double a = 0, cx = 0, cy = 0, sxx = 0, syy = 0, sxy = 0;
  for (int k = 0; k < n; ++k) {
    const Vec2 p = at(k) - o, q = at((k + 1) % n) - o;
    const double cr = p.x * q.y - q.x * p.y;
    a += cr, cx += (p.x + q.x) * cr, cy += (p.y + q.y) * cr;
    sxx += (p.x * p.x + p.x * q.x + q.x * q.x) * cr;
    syy += (p.y * p.y + p.y * q.y + q.y * q.y) * cr;
    sxy += (p.x * q.y + 2 * p.x * p.y + 2 * q.x * q.y + q.x * p.y) * cr;
  }
  if (!(std::fabs(a) > 0)) return 0;
  a /= 2, cx /= 6 * a, cy /= 6 * a;
  const double mxx = sxx / 12 / a - cx * cx, myy = syy / 12 / a - cy * cy, mxy = sxy / 24 / a - cx * cy;
  // A (near) isotropic piece has no longest direction: call it 0.
  if (std::hypot(mxx - myy, 2 * mxy) <= 1e-9 * (mxx + myy)) return 0;
  double deg = 0.5 * std::atan2(2 * mxy, mxx - myy) * 180 / M_PI;
  if (deg < 0) deg += 180;
  return deg >= 180 ? 0 : deg;
}

}  // namespace

double LongestDirection(const Polygon& poly) {
  return MajorAxis(static_cast<int>(poly.size()), [&poly](int k) { return poly[static_cast<size_t>(k)]; });
}

Palette CatalogPalette(const Catalog& catalog) {
  Palette p;
  p.name = "catalog";
  p.mode = PaletteMode::Discrete;
  for (const Glass& g : catalog.glasses) p.entries.push_back({g.code, g.srgb, 1.0, g.name});
  return p;
}

namespace {

// Without a catalogue: a smooth cathedral glass per palette code, coloured
// by the first cell of that code.
Catalog PaletteGlasses(const CellColors& colors, std::vector<int>& glass) {
  Catalog c;
  c.source = "palette";
  std::map<std::string, int> index;
  glass.resize(colors.codes.size());
  for (size_t k = 0; k < colors.codes.size(); ++k) {
    auto [it, fresh] = index.emplace(colors.codes[k], static_cast<int>(c.glasses.size()));
    if (fresh) {
      Glass g;
      g.code = g.name = colors.codes[k];
      g.srgb = colors.colors[k];
      c.glasses.push_back(g);
    }
    glass[k] = it->second;
  }
  return c;
}

}  // namespace

WindowGlass AssignGlass(const Layout& layout, CellColors& colors, const GlassOptions& o) {
  WindowGlass w;
  const size_t n = colors.colors.size();
  if (o.catalog) {
    w.glasses = *o.catalog;
    w.glass.resize(n);
    for (size_t k = 0; k < n; ++k) {
      int g = FindGlass(w.glasses, colors.codes[k]);
      if (g < 0) g = NearestGlass(w.glasses, colors.colors[k]);
      w.glass[k] = g;
      colors.colors[k] = w.glasses.glasses[static_cast<size_t>(g)].srgb;
      colors.codes[k] = w.glasses.glasses[static_cast<size_t>(g)].code;
    }
  } else {
    w.glasses = PaletteGlasses(colors, w.glass);
  }
  w.grain.resize(n);
  for (CellView c : layout.subdivision.cells())
    w.grain[static_cast<size_t>(c.id())] = o.grain_deg ? *o.grain_deg : MajorAxis(c.size(), [&c](int k) { return c.vertex(k); });
  return w;
}

}  // namespace glassgen
