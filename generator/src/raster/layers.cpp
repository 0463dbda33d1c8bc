// Image layers: scanline rasterisation of the exact cells, analytic lead
// coverage, the glass look (layers.h); PNG files in raster/layer_png.h.
#include "raster/layers.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "color/colors.h"
#include "color/palette.h"
#include "util/format.h"
#include "util/error.h"
#include "raster/curved_cells.h"
#include "raster/glass_look.h"
#include "raster/layer_png.h"
#include "util/output_set.h"
#include "util/parallel.h"

namespace glassgen {
namespace detail {

constexpr int kMaxVerts = 96;  // clipped cell: <= 12-ish edges + 4 clip edges, with room

// Clips convex `in` (n vertices) to a*x + b*y <= c; returns the vertex count.
// Each vertex's distance is computed once and carried to the next edge, and
// the wrap to vertex 0 is a compare, not a division: the per-column clips of
// AddGlassArea are most of the per-cell cost at 32 texels a cell. Each
// result is the plain clip's expression on the same values, so the same bits.
inline int ClipLe(const Vec2* in, int n, Vec2* out, double a, double b, double c) {
  int m = 0;
  if (n <= 0) return 0;
  double dp = a * in[0].x + b * in[0].y - c;
  for (int k = 0; k < n; ++k) {
    const Vec2 p = in[k], q = in[k + 1 < n ? k + 1 : 0];
    const double dq = a * q.x + b * q.y - c;
    if (dp <= 0) out[m++] = p;
    if ((dp < 0 && dq > 0) || (dp > 0 && dq < 0)) {
      const double t = dp / (dp - dq);
      out[m++] = {p.x + t * (q.x - p.x), p.y + t * (q.y - p.y)};
    }
    if (m >= kMaxVerts - 1) break;
    dp = dq;
  }
  return m;
}

inline double AbsArea(const Vec2* v, int n) {
  double s = 0;
  for (int k = 0; k < n; ++k) s += Cross(v[k], v[k + 1 < n ? k + 1 : 0]);
  return std::fabs(0.5 * s);
}

double ClippedArea(const Polygon& poly, double x0, double y0, double x1, double y1) {
  Vec2 a[kMaxVerts], b[kMaxVerts];
  int n = static_cast<int>(std::min<size_t>(poly.size(), kMaxVerts / 2));
  std::copy(poly.begin(), poly.begin() + n, a);
  n = ClipLe(a, n, b, -1, 0, -x0);
  n = ClipLe(b, n, a, 1, 0, x1);
  n = ClipLe(a, n, b, 0, -1, -y0);
  n = ClipLe(b, n, a, 0, 1, y1);
  return n >= 3 ? AbsArea(a, n) : 0;
}

// x-extent of a convex polygon on the line y = Y; false when it misses.
inline bool SpanAt(const Polygon& p, double Y, double& xl, double& xr) {
  xl = 1e300, xr = -1e300;
  const size_t n = p.size();
  for (size_t k = 0; k < n; ++k) {
    const Vec2 a = p[k], b = p[k + 1 < n ? k + 1 : 0];
    if ((a.y <= Y && Y <= b.y) || (b.y <= Y && Y <= a.y)) {
      if (a.y == b.y) {
        xl = std::min({xl, a.x, b.x}), xr = std::max({xr, a.x, b.x});
      } else {
        const double x = a.x + (Y - a.y) * (b.x - a.x) / (b.y - a.y);
        xl = std::min(xl, x), xr = std::max(xr, x);
      }
    }
  }
  return xl <= xr;
}

struct EdgeLine { double nx, ny, c, r; int nb; };  // inside distance d = nx x + ny y + c (mm)

struct CellGeom {
  Polygon tex;    // polygon, texel coordinates (y down)
  Polygon glass;  // inset glass polygon, texel coordinates (may be empty)
  std::vector<EdgeLine> edges;
  std::vector<EdgeLine> outline;  // outline lines within border_came of the cell
  double y0 = 0, y1 = 0;  // texel rows spanned by tex
};

// Cells by band of `rows` texel rows, in id order.
std::vector<std::vector<int>> CellsByBand(const std::vector<CellGeom>& geom, int nbands, int rows) {
  std::vector<std::vector<int>> bands(static_cast<size_t>(nbands));
  for (size_t id = 0; id < geom.size(); ++id) {
    int b0 = std::clamp(static_cast<int>(std::floor(geom[id].y0)) / rows, 0, nbands - 1);
    int b1 = std::clamp(static_cast<int>(std::ceil(geom[id].y1)) / rows, 0, nbands - 1);
    for (int b = b0; b <= b1; ++b) bands[static_cast<size_t>(b)].push_back(static_cast<int>(id));
  }
  return bands;
}

// --border-falloff F: the lead as a linear ramp of the signed distance over F
// at (x, y) mm, inside cell g.
inline float FalloffLead(const CellGeom& g, double x, double y, double falloff) {
  double s = 1e300;
  for (const EdgeLine& e : g.edges) s = std::min(s, e.nx * x + e.ny * y + e.c - e.r);
  for (const EdgeLine& e : g.outline) s = std::min(s, e.nx * x + e.ny * y + e.c - e.r);
  return static_cast<float>(std::clamp(0.5 - s / falloff, 0.0, 1.0));
}

// Without lead: the colour and density at (x, y) mm in cell `id` as a
// partition of unity over the cell and its neighbours: weight
// clamp(0.5 + s / blend) of the signed distance s into each cell,
// normalised. Continuous everywhere (distances are), 50/50 on an edge.
void BlendNeighbours(const Subdivision& sub, const std::vector<std::array<double, 3>>& lin,
                     const std::vector<double>& dens, const CellGeom& g, int id, double x, double y, double blend,
                     double col[3], double& rho) {
  double s_own = 1e300;
  for (const EdgeLine& e : g.edges) s_own = std::min(s_own, e.nx * x + e.ny * y + e.c);
  if (!(s_own < 0.5 * blend)) return;
  const double w_own = std::min(1.0, 0.5 + s_own / blend);
  double acc[3] = {w_own * col[0], w_own * col[1], w_own * col[2]}, acc_rho = w_own * rho, wsum = w_own;
  const CellView own = sub.cell(id);
  for (int e = 0; e < own.size(); ++e) {
    const int nb = own.across(e);
    if (nb == kBorder) continue;
    const CellView q = sub.cell(nb);
    double d2 = 1e300;
    for (int k = 0; k < q.size(); ++k) {
      const Vec2 a = q.vertex(k), ab = q.vertex((k + 1) % q.size()) - a;
      const double t = std::clamp(((x - a.x) * ab.x + (y - a.y) * ab.y) / Dot(ab, ab), 0.0, 1.0);
      const double dx = x - a.x - t * ab.x, dy = y - a.y - t * ab.y;
      d2 = std::min(d2, dx * dx + dy * dy);
    }
    const double w = 0.5 - std::sqrt(d2) / blend;
    if (w <= 0) continue;
    for (int k = 0; k < 3; ++k) acc[k] += w * lin[static_cast<size_t>(nb)][k];
    acc_rho += w * dens[static_cast<size_t>(nb)];
    wsum += w;
  }
  for (int k = 0; k < 3; ++k) col[k] = acc[k] / wsum;
  rho = acc_rho / wsum;
}

// Cell `id` into the id layer: texel centres inside its polygon, rows [r0, r1).
void RasterizeId(const CellGeom& g, int id, int r0, int r1, int W, int32_t* ids) {
  const int ra = std::max(r0, static_cast<int>(std::ceil(g.y0 - 0.5))), rb = std::min(r1 - 1, static_cast<int>(std::floor(g.y1 - 0.5)));
  for (int r = ra; r <= rb; ++r) {
    double xl, xr;
    if (!SpanAt(g.tex, r + 0.5, xl, xr)) continue;
    const int c0 = std::max(0, static_cast<int>(std::ceil(xl - 0.5))), c1 = std::min(W - 1, static_cast<int>(std::floor(xr - 0.5)));
    int32_t* row = &ids[static_cast<size_t>(r) * W];
    for (int c = c0; c <= c1; ++c) row[c] = id;
  }
}

// Adds the cell's glass area to every texel of rows [r0, r1), exactly:
// strips of the glass polygon, cut at every column.
void AddGlassArea(const CellGeom& g, int r0, int r1, int W, float* glass) {
  if (g.glass.size() < 3) return;
  Vec2 qa[kMaxVerts], qb[kMaxVerts], qc[kMaxVerts];
  double gy0 = 1e300, gy1 = -1e300;
  for (Vec2 p : g.glass) gy0 = std::min(gy0, p.y), gy1 = std::max(gy1, p.y);
  const int sa = std::max(r0, static_cast<int>(std::floor(gy0))), sb = std::min(r1 - 1, static_cast<int>(std::ceil(gy1)) - 1);
  const int ng = static_cast<int>(g.glass.size());
  for (int r = sa; r <= sb; ++r) {
    int m = ClipLe(g.glass.data(), ng, qa, 0, -1, -r);
    m = ClipLe(qa, m, qb, 0, 1, r + 1);
    if (m < 3) continue;
    double qx0 = 1e300, qx1 = -1e300;
    for (int k = 0; k < m; ++k) qx0 = std::min(qx0, qb[k].x), qx1 = std::max(qx1, qb[k].x);
    int f0 = 0, f1 = 0;  // fully covered columns [f0, f1)
    double la, lb, ra_, rb_;
    if (r >= gy0 && r + 1 <= gy1 && SpanAt(g.glass, r, la, ra_) && SpanAt(g.glass, r + 1, lb, rb_)) {
      f0 = static_cast<int>(std::ceil(std::max(la, lb)));
      f1 = static_cast<int>(std::floor(std::min(ra_, rb_)));
      if (f1 < f0) f0 = f1 = 0;
    }
    float* grow = &glass[static_cast<size_t>(r) * W];
    const int ca = std::max(0, static_cast<int>(std::floor(qx0))), cb = std::min(W, static_cast<int>(std::ceil(qx1)));
    auto left_area = [&](double x) {  // area of the strip polygon left of x
      int k = ClipLe(qb, m, qc, 1, 0, x);
      return k >= 3 ? AbsArea(qc, k) : 0.0;
    };
    const double total = AbsArea(qb, m);
    auto partial = [&](int from, int to) {
      double prev = from <= qx0 ? 0.0 : left_area(from);
      for (int c = from; c < to; ++c) {
        double next = c + 1 >= qx1 ? total : left_area(c + 1);
        grow[c] += static_cast<float>(next - prev);
        prev = next;
      }
    };
    if (f1 > f0) {
      const int fa = std::max(ca, f0), fb = std::min(cb, f1);
      partial(ca, fa);
      for (int c = fa; c < fb; ++c) grow[c] += 1.0f;
      partial(std::max(fa, fb), cb);
    } else {
      partial(ca, cb);
    }
  }
}

}  // namespace detail

LayerSize ChooseLayerSize(double w, double h, double px_per_mm, int max_screen_px, double max_mb) {
  LayerSize s;
  const char* flag = px_per_mm > 0 ? "--px-per-mm" : "--max-screen-px";
  s.px_per_mm = px_per_mm > 0 ? px_per_mm : 2.0 * max_screen_px / std::max(w, h);
  const double W = std::max(1.0, std::round(w * s.px_per_mm)), H = std::max(1.0, std::round(h * s.px_per_mm));
  const double mb = W * H * kBytesPerTexel / (1024.0 * 1024.0);
  if (W > 65535 || H > 65535 || mb > max_mb) {
    char buf[320];
    std::snprintf(buf, sizeof buf,
                  "%s: a %.0f x %.0f texel map needs %.0f MB (limit %.0f MB, max 65535 texels a side); "
                  "lower %s or raise --max-image-mb",
                  flag, W, H, mb, max_mb, flag);
    throw InputError(buf);
  }
  s.width = static_cast<int>(W), s.height = static_cast<int>(H);
  return s;
}

Layers RasterizeLayers(const Layout& layout, const std::vector<uint32_t>& colors,
                       const std::vector<double>& densities, const LayerSize& size,
                       const LayerOptions& o, LayerMask mask) {
  using namespace detail;
  Layers L;
  L.width = size.width, L.height = size.height, L.px_per_mm = size.px_per_mm;
  const int W = L.width, H = L.height;
  const double Hmm = layout.outline.height;
  const double sx = layout.outline.width / W, sy = Hmm / H;  // mm per texel
  const size_t nt = static_cast<size_t>(W) * H;
  L.id.assign(nt, -1);
  // The lead layer first accumulates the glass area of each texel, then
  // becomes 1 - glass in the per-texel pass.
  L.lead.assign(nt, 0.0f);
  float* glass = L.lead.data();
  if (mask.color) {
    L.filter.assign(nt, 0.0f);
    L.color.assign(nt * 3, 0);
  }
  const bool lead = o.came > 0;
  const Subdivision& sub = layout.subdivision;
  const size_t nc = static_cast<size_t>(sub.cell_count());
  // Half-widths: interior edges came / 2; the outline max(border_came, came / 2)
  // (its edges are cell edges too). With rb >= ri the half-plane glass is exact.
  const double ri = lead ? 0.5 * o.came : 0.0, rb = std::max(o.border_came, ri);

  // Per-cell geometry.
  std::vector<CellGeom> geom(nc);
  std::vector<CurvedCellGeom> curved_geom(sub.curved() ? nc : 0);
  const TexelFrame frame{W, sx, sy, Hmm};
  auto to_tex = [&](Vec2 p) { return Vec2{p.x / sx, (Hmm - p.y) / sy}; };
  ParallelFor(static_cast<int>(nc), o.threads, [&](int id) {
    const CellView c = sub.cell(id);
    CellGeom& g = geom[static_cast<size_t>(id)];
    const int n = c.size();
    Vec2 a[kMaxVerts], b[kMaxVerts];
    int m = std::min(n, kMaxVerts / 2);
    for (int k = 0; k < m; ++k) a[k] = c.vertex(k);
    g.edges.reserve(static_cast<size_t>(n));
    for (int k = 0; k < n; ++k) {
      const Vec2 p = c.vertex(k), q = c.vertex((k + 1) % n);
      const double len = std::sqrt((q.x - p.x) * (q.x - p.x) + (q.y - p.y) * (q.y - p.y));
      if (!(len > 0)) continue;
      const double nx = -(q.y - p.y) / len, ny = (q.x - p.x) / len;  // inward (CCW)
      const int nb = c.across(k);
      const double r = nb == kBorder ? rb : ri;
      g.edges.push_back({nx, ny, -(nx * p.x + ny * p.y), r, nb});
      // Glass: d >= r  <=>  -n.x <= -(n.p) - r... written as a x + b y <= c.
      if (r > 0 && m >= 3) {
        m = ClipLe(a, m, b, -nx, -ny, -(nx * p.x + ny * p.y) - r);
        std::copy(b, b + m, a);
      }
    }
    // The border came covers every point within border_came of the outline,
    // also in cells that do not touch it: clip by the outline lines in reach.
    if (rb > 0 && m >= 3) {
      const Polygon& ol = layout.outline.polygon;
      for (size_t k = 0; k < ol.size() && m >= 3; ++k) {
        const Vec2 p = ol[k], q = ol[(k + 1) % ol.size()];
        const double len = std::sqrt((q.x - p.x) * (q.x - p.x) + (q.y - p.y) * (q.y - p.y));
        if (!(len > 0)) continue;
        const double nx = -(q.y - p.y) / len, ny = (q.x - p.x) / len;
        double dmin = 1e300;
        for (int k2 = 0; k2 < n; ++k2) dmin = std::min(dmin, nx * (c.vertex(k2).x - p.x) + ny * (c.vertex(k2).y - p.y));
        if (dmin >= rb) continue;
        g.outline.push_back({nx, ny, -(nx * p.x + ny * p.y), rb, kBorder});
        m = ClipLe(a, m, b, -nx, -ny, -(nx * p.x + ny * p.y) - rb);
        std::copy(b, b + m, a);
      }
    }
    g.tex.reserve(static_cast<size_t>(n));
    for (int k = 0; k < n; ++k) g.tex.push_back(to_tex(c.vertex(k)));
    if (m >= 3) {
      g.glass.reserve(static_cast<size_t>(m));
      for (int k = 0; k < m; ++k) g.glass.push_back(to_tex(a[k]));
    }
    g.y0 = 1e300, g.y1 = -1e300;
    for (Vec2 p : g.tex) g.y0 = std::min(g.y0, p.y), g.y1 = std::max(g.y1, p.y);
    if (!curved_geom.empty()) {  // --lines curved: rings of arcs (raster/curved_cells.h)
      CurvedCellGeom& cg = curved_geom[static_cast<size_t>(id)];
      cg = MakeCurvedCell(c, ri, rb, layout.outline.polygon, frame);
      g.y0 = cg.y0, g.y1 = cg.y1;
    }
  });

  // Cells by band of rows, in id order.
  const int kBand = 32;
  const int nbands = (H + kBand - 1) / kBand;
  const std::vector<std::vector<int>> bands = CellsByBand(geom, nbands, kBand);
  const bool look = mask.color && o.look.amount > 0 && o.look.octaves > 0;
  GlassLook grids = o.look;
  if (!look) grids.octaves = 0;
  const Turbulence turbulence(grids, W, H, sx, sy, Hmm, o.threads);

  // Linear colours per cell.
  std::vector<std::array<double, 3>> lin(nc, {0.5, 0.5, 0.5});
  std::vector<double> dens(nc, 1.0);
  for (size_t id = 0; id < nc; ++id) {
    if (id < colors.size()) UnpackLinear(colors[id], lin[id].data());
    if (id < densities.size()) dens[id] = densities[id];
  }
  static const SrgbLut lut;

  ParallelFor(nbands, o.threads, [&](int band) {
    const int r0 = band * kBand, r1 = std::min(H, r0 + kBand);
    for (int id : bands[static_cast<size_t>(band)]) {
      if (!curved_geom.empty()) {
        RasterizeIdCurved(curved_geom[static_cast<size_t>(id)], id, r0, r1, frame, L.id.data());
        AddGlassAreaCurved(curved_geom[static_cast<size_t>(id)], r0, r1, frame, glass);
        continue;
      }
      RasterizeId(geom[static_cast<size_t>(id)], id, r0, r1, W, L.id.data());
      AddGlassArea(geom[static_cast<size_t>(id)], r0, r1, W, glass);
    }
    // Per row: the lead from the glass area (or the falloff ramp), then
    // colour and density of the texels inside a cell.
    std::vector<double> mix(look ? static_cast<size_t>(W) : 0);
    for (int r = r0; r < r1; ++r) {
      const size_t row0 = static_cast<size_t>(r) * W;
      const int32_t* ids = L.id.data() + row0;
      float* lead_row = L.lead.data() + row0;  // holds the glass area until here
      const double y = Hmm - (r + 0.5) * sy;
      if (o.border_falloff > 0) {
        for (int c = 0; c < W; ++c) {
          if (ids[c] < 0 || curved_geom.empty()) {
            lead_row[c] = ids[c] < 0 ? 1.0f : FalloffLead(geom[static_cast<size_t>(ids[c])], (c + 0.5) * sx, y, o.border_falloff);
            continue;
          }
          const double d = CurvedGlassDistance(sub.cell(ids[c]), ri, rb, layout.outline.polygon, (c + 0.5) * sx, y);
          lead_row[c] = static_cast<float>(std::clamp(0.5 - d / o.border_falloff, 0.0, 1.0));
        }
      } else {
        for (int c = 0; c < W; ++c) lead_row[c] = std::clamp(1.0f - lead_row[c], 0.0f, 1.0f);
      }
      if (!mask.color) continue;
      if (look) {
        turbulence.Row(r, W, mix.data());
        for (double& m : mix) m = GlassMix(o.look, m);
      }
      float* filter_row = L.filter.data() + row0;
      uint8_t* color_row = L.color.data() + 3 * row0;
      if (lead || !(o.blend > 0)) {  // no blend: runs of one cell
        for (int c = 0; c < W;) {
          const int id = ids[c];
          int e = c + 1;
          while (e < W && ids[e] == id) ++e;
          if (id >= 0)  // else outside the outline: clear, black
            ShadeRun(lin[static_cast<size_t>(id)], dens[static_cast<size_t>(id)], look ? mix.data() + c : nullptr,
                     e - c, filter_row + c, color_row + 3 * static_cast<size_t>(c), lut);
          c = e;
        }
        continue;
      }
      for (int c = 0; c < W; ++c) {
        const int id = ids[c];
        if (id < 0) continue;  // centre outside the outline: clear, black
        double col[3] = {lin[static_cast<size_t>(id)][0], lin[static_cast<size_t>(id)][1], lin[static_cast<size_t>(id)][2]};
        double rho = dens[static_cast<size_t>(id)];
        if (!lead && o.blend > 0)
          BlendNeighbours(sub, lin, dens, geom[static_cast<size_t>(id)], id, (c + 0.5) * sx, y, o.blend, col, rho);
        if (look) ApplyGlassMix(mix[static_cast<size_t>(c)], col, rho);
        filter_row[c] = static_cast<float>(rho);
        uint8_t* px = color_row + 3 * static_cast<size_t>(c);
        px[0] = lut(col[0]), px[1] = lut(col[1]), px[2] = lut(col[2]);
      }
    }
  });
  return L;
}

// ---- NAME.inc section.
std::string TextureInc(const std::string& n, const LayerSize& size, bool with_images, bool foil) {
  // Each material is the scene's when it declared one first, else the
  // library's (stainedglass.inc, which NAME.inc includes).
  auto guarded = [&n](const std::string& id, const std::string& value) {
    return "#ifndef(" + n + id + ") #declare " + n + id + " = " + value + " #end\n";
  };
  std::string s;
  s += "#declare " + n + "_Px_Per_Mm = " + Shortest(size.px_per_mm) + ";  // image-layer texels per mm\n";
  s += "// The glass is lit through: little diffuse, a sharp highlight, a faint reflection.\n";
  s += guarded("_Finish", "finish { SG_F_Glass }");
  // With copper foil the lines between pieces are solder, not lead.
  s += guarded("_Lead_Finish", foil ? "finish { SG_F_Solder }" : "finish { SG_F_Lead }");
  s += guarded("_Lead_Color", foil ? "SG_C_Solder;" : "SG_C_Lead;");
  s += guarded("_Clear_Color", "SG_C_Clear;");
  if (!with_images) {
    s += "// No image layers were written (--formats without png): plain glass.\n";
    s += "#declare " + n + "_Pigment = pigment { rgbf <0.8, 0.8, 0.8, 0.95> }\n";
    s += guarded("_Texture", "texture { pigment { " + n + "_Pigment } finish { " + n + "_Finish } }");
    return s;
  }
  const std::string col = n + "_color.png", fil = n + "_filter.png", lea = n + "_lead.png";
  s += "// Image layers (found in the working directory or the library path):\n";
  s += "// " + col + " (sRGB colour), " + fil + " (pigment density, linear), " + lea + " (lead coverage, linear).\n";
  s += "// Each covers <0,0>-<1,1> (planar, once) and is scaled to the window below.\n";
  s += "#declare " + n + "_Color_Pigment = pigment { image_map { png \"" + col + "\" gamma srgb map_type 0 once filter all 1 } }\n";
  s += "#declare " + n + "_Glass_Pigment = pigment {\n  image_pattern { png \"" + fil + "\" gamma 1.0 map_type 0 once }\n"
       "  pigment_map { [0 " + n + "_Clear_Color] [1 " + n + "_Color_Pigment] }\n}\n";
  const std::string scale = "  scale <" + n + "_Width, " + n + "_Height, 1>\n";
  const std::string lead_pattern = "  image_pattern { png \"" + lea + "\" gamma 1.0 map_type 0 once }\n";
  s += "// Colour and filter per texel, lead dark; x in [0, " + n + "_Width], y in [0, " + n + "_Height].\n";
  s += "#declare " + n + "_Pigment = pigment {\n" + lead_pattern + "  pigment_map { [0 " + n + "_Glass_Pigment] [1 " +
       n + "_Lead_Color] }\n" + scale + "}\n";
  s += "// For a single-surface pane: glass finish on the glass, lead finish on the lead.\n";
  s += guarded("_Texture", "texture {\n" + lead_pattern + "  texture_map {\n    [0 pigment { " + n +
                               "_Glass_Pigment } finish { " + n + "_Finish }]\n    [1 pigment { " + n +
                               "_Lead_Color } finish { " + n + "_Lead_Finish }]\n  }\n" + scale + "}");
  return s;
}

// ---- The stage's files and its NAME.json section.
void WriteImageLayers(const Layers& l, const std::string& name, OutputSet& out, int threads) {
  WriteLayerPngs(l, {out.Stage(name + "_color.png"), out.Stage(name + "_filter.png"), out.Stage(name + "_lead.png"),
                     out.Stage(name + "_id.png")}, threads);
}

void WriteImagesJson(const std::string& n, const LayerSize& size, JsonWriter& w) {
  w.Raw("{").Key("color", false).String(n + "_color.png").Key("filter").String(n + "_filter.png");
  w.Key("lead").String(n + "_lead.png").Key("id").String(n + "_id.png");
  w.Key("px_per_mm").Number(size.px_per_mm).Key("width").Int(size.width).Key("height").Int(size.height).Raw("}");
}

}  // namespace glassgen
