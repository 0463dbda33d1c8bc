// libglassgen_pdf.so: the print PDF (export/pdf.h) drawn with cairo, the
// only code of glassgen that links cairo (and through it fontconfig,
// freetype, pixman, X11: 18 libraries whose loading cost every run ~1.8 ms
// of CPU). Exports glassgen_pdf_api.
#include <algorithm>
#include <cmath>
#include <cairo-pdf.h>
#include <cairo.h>
#include <memory>
#include <new>

#include "export/pdf.h"

namespace glassgen {
namespace {

constexpr double kPtPerMm = 72.0 / 25.4;
// Fixed, so that the same inputs give the same bytes (cairo would write the current time).
const char* kCreateDate = "2000-01-01T00:00:00Z";

void SetRgb(cairo_t* cr, uint32_t c) {
  cairo_set_source_rgb(cr, ((c >> 16) & 0xFF) / 255.0, ((c >> 8) & 0xFF) / 255.0, (c & 0xFF) / 255.0);
}

void PathOf(cairo_t* cr, const std::vector<Vec2>& pts, bool close) {
  cairo_new_path(cr);
  for (size_t k = 0; k < pts.size(); ++k)
    k ? cairo_line_to(cr, pts[k].x, pts[k].y) : cairo_move_to(cr, pts[k].x, pts[k].y);
  if (close) cairo_close_path(cr);
}

void Stroke(cairo_t* cr, double width, uint32_t color) {
  cairo_set_line_width(cr, width);
  SetRgb(cr, color);
  cairo_stroke(cr);
}

// Text with its baseline at `at` (start or centre), size in mm.
void DrawText(cairo_t* cr, Vec2 at, double size, const std::string& text, bool bold, bool centred, uint32_t color) {
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL,
                         bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size);
  double x = at.x;
  if (centred) {
    cairo_text_extents_t e;
    cairo_text_extents(cr, text.c_str(), &e);
    x -= 0.5 * e.x_advance;
  }
  SetRgb(cr, color);
  cairo_move_to(cr, x, at.y);
  cairo_show_text(cr, text.c_str());
  cairo_new_path(cr);
}

void DrawShape(cairo_t* cr, const Shape& s) {
  switch (s.kind) {
    case Shape::kText: DrawText(cr, s.pts[0], s.size, s.text, s.bold, s.centred, s.color); return;
    case Shape::kLine: PathOf(cr, s.pts, false); return Stroke(cr, s.stroke, s.color);
    case Shape::kPolygon:
      PathOf(cr, s.pts, true);
      if (s.fill >= 0) {
        SetRgb(cr, static_cast<uint32_t>(s.fill));
        s.stroke > 0 ? cairo_fill_preserve(cr) : cairo_fill(cr);
      }
      if (s.stroke > 0) Stroke(cr, s.stroke, s.color);
      return;
    case Shape::kCircle:
      cairo_new_path(cr);
      cairo_arc(cr, s.pts[0].x, s.pts[0].y, s.size, 0, 2 * 3.14159265358979323846);
      return Stroke(cr, s.stroke, s.color);
    case Shape::kFrame: {
      // An even-odd ring: its outer edge is exactly at the corners.
      const Vec2 a = s.pts[0], b = s.pts[1];
      cairo_new_path(cr);
      cairo_rectangle(cr, a.x, a.y, b.x - a.x, b.y - a.y);
      cairo_rectangle(cr, a.x + s.size, a.y + s.size, b.x - a.x - 2 * s.size, b.y - a.y - 2 * s.size);
      cairo_set_fill_rule(cr, CAIRO_FILL_RULE_EVEN_ODD);
      SetRgb(cr, s.color);
      cairo_fill(cr);
      cairo_set_fill_rule(cr, CAIRO_FILL_RULE_WINDING);
      return;
    }
  }
}

// ---- The pattern in its own frame (y down), culled to the page's view.
struct View {
  Vec2 v0, v1;
  double H;
  Vec2 P(Vec2 layout) const { return {layout.x, H - layout.y}; }
  bool Meets(const Polygon& poly, double r) const {
    double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
    for (Vec2 p : poly) {
      const Vec2 q = P(p);
      x0 = std::min(x0, q.x), y0 = std::min(y0, q.y), x1 = std::max(x1, q.x), y1 = std::max(y1, q.y);
    }
    return x0 - r <= v1.x && v0.x <= x1 + r && y0 - r <= v1.y && v0.y <= y1 + r;
  }
  std::vector<Vec2> Flip(const Polygon& poly) const {
    std::vector<Vec2> o;
    for (Vec2 p : poly) o.push_back(P(p));
    return o;
  }
};

// --lines curved: an arc from the current point a to b as cairo's own arc
// (a vector curve). The frame is flipped (y down), which turns the bulge's
// sign; the centre and radius follow from the bulge as in geom/arc.h
// (computed here: this library links nothing of glassgen's).
void ArcTo(cairo_t* cr, Vec2 a, Vec2 b, double bulge) {
  if (bulge == 0) return cairo_line_to(cr, b.x, b.y);
  const double q = -bulge, dx = b.x - a.x, dy = b.y - a.y, k = (1 - q * q) / (4 * q);
  const double cx = 0.5 * (a.x + b.x) - k * dy, cy = 0.5 * (a.y + b.y) + k * dx;
  const double r = std::hypot(dx, dy) * (1 + q * q) / (4 * std::fabs(q));
  const double t0 = std::atan2(a.y - cy, a.x - cx), t1 = std::atan2(b.y - cy, b.x - cx);
  q > 0 ? cairo_arc(cr, cx, cy, r, t0, t1) : cairo_arc_negative(cr, cx, cy, r, t0, t1);
}

// How far a template's arcs reach beyond its vertices' box: a bulge b bows
// |b| / 2 of its chord off it.
double BulgeReach(const Piece& p) {
  double reach = 0;
  for (size_t k = 0; k < p.cut_bulges.size(); ++k) {
    const Vec2 a = p.cut[k], b = p.cut[(k + 1) % p.cut.size()];
    reach = std::max(reach, 0.5 * std::fabs(p.cut_bulges[k]) * std::hypot(b.x - a.x, b.y - a.y));
  }
  return reach;
}

// A ring of arcs (points and bulges, layout frame) as a closed path.
void RingPath(cairo_t* cr, const View& v, const Polygon& pts, const std::vector<double>& bulges) {
  cairo_new_path(cr);
  const Vec2 start = v.P(pts[0]);
  cairo_move_to(cr, start.x, start.y);
  for (size_t k = 0; k < pts.size(); ++k) ArcTo(cr, v.P(pts[k]), v.P(pts[(k + 1) % pts.size()]), bulges[k]);
  cairo_close_path(cr);
}

void DrawCartoon(cairo_t* cr, const PatternDoc& d, const View& v) {
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  for (const LeadEdge& l : d.set->lead) {
    // A curve stays within its band: a quarter of its chord each side.
    const double reach = l.bulges.empty() ? 0 : 0.25 * std::hypot(l.b.x - l.a.x, l.b.y - l.a.y);
    if (!v.Meets({l.a, l.b}, d.heart + reach)) continue;
    if (l.bulges.empty()) {
      PathOf(cr, {v.P(l.a), v.P(l.b)}, false);
    } else {
      cairo_new_path(cr);
      Vec2 from = v.P(l.a);
      cairo_move_to(cr, from.x, from.y);
      for (size_t i = 0; i < l.bulges.size(); ++i) {
        const Vec2 to = v.P(i < l.joints.size() ? l.joints[i] : l.b);
        ArcTo(cr, from, to, l.bulges[i]);
        from = to;
      }
    }
    Stroke(cr, d.heart, 0x000000);
  }
  PathOf(cr, v.Flip(d.set->inner_outline), true);
  Stroke(cr, d.heart, 0x000000);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_MITER);
  PathOf(cr, v.Flip(d.layout->outline.polygon), true);
  Stroke(cr, 0.25, 0x000000);
}

void DrawCuts(cairo_t* cr, const PatternDoc& d, const View& v) {
  for (int pi : d.set->order) {
    const Piece& p = d.set->pieces[static_cast<size_t>(pi)];
    if (p.cut.size() < 3 || !v.Meets(p.cut, 0.1 + BulgeReach(p))) continue;
    if (p.cut_bulges.empty()) PathOf(cr, v.Flip(p.cut), true);
    else RingPath(cr, v, p.cut, p.cut_bulges);
    Stroke(cr, 0.025, 0xff0000);
  }
}

void DrawLabels(cairo_t* cr, const detail::PdfInput& in, const View& v) {
  const PatternDoc& d = *in.doc;
  for (size_t pi = 0; pi < d.set->pieces.size(); ++pi) {
    const Piece& p = d.set->pieces[pi];
    if (p.covered) continue;
    const double fs = in.label_size[pi];
    const Vec2 at = v.P(in.label_at[pi]);
    if (!v.Meets({in.label_at[pi]}, 4 * fs)) continue;
    DrawText(cr, {at.x, at.y - 0.05 * fs}, fs, std::to_string(p.number), true, true, 0x000000);
    DrawText(cr, {at.x, at.y + 0.85 * fs}, 0.75 * fs, d.codes[pi], false, true, 0x000000);
  }
}

void DrawGrain(cairo_t* cr, const PatternDoc& d, const View& v) {
  if (!d.arrows) return;
  for (const auto& a : *d.arrows) {
    if (a.size() != 5 || !v.Meets(a, 1)) continue;
    PathOf(cr, {v.P(a[0]), v.P(a[1])}, false);
    Stroke(cr, 0.35, 0x1f5fbf);
    PathOf(cr, {v.P(a[2]), v.P(a[3]), v.P(a[4])}, false);
    Stroke(cr, 0.35, 0x1f5fbf);
  }
}

void DrawWarnings(cairo_t* cr, const detail::PdfInput& in, const View& v) {
  const PatternDoc& d = *in.doc;
  const PieceSet& set = *d.set;
  for (size_t pi = 0; pi < set.pieces.size(); ++pi) {
    const PieceCut& c = d.report->pieces[pi];
    const unsigned flags = c.flags & ~static_cast<unsigned>(kCutShortEdge);
    if (!flags || set.pieces[pi].covered) continue;
    const double r = std::clamp(c.width * 0.45, 2.0, 12.0);
    if (!v.Meets({in.label_at[pi]}, r + 10)) continue;
    const Vec2 at = v.P(in.label_at[pi]);
    cairo_new_path(cr);
    cairo_arc(cr, at.x, at.y, r, 0, 2 * 3.14159265358979323846);
    Stroke(cr, 0.6, 0xff8c00);
    DrawText(cr, {at.x, at.y - r - 0.6}, 2, in.flag_names[pi], false, true, 0xff8c00);
  }
  for (int e : d.report->short_edges) {
    const LeadEdge& l = set.lead[static_cast<size_t>(e)];
    const Vec2 m = v.P(0.5 * (l.a + l.b));
    cairo_new_path(cr);
    cairo_arc(cr, m.x, m.y, 3, 0, 2 * 3.14159265358979323846);
    Stroke(cr, 0.6, 0xc000c0);
  }
  const double dash[] = {6, 4};
  cairo_set_dash(cr, dash, 2, 0);
  for (const Hinge& h : d.report->hinges) {
    PathOf(cr, {v.P(h.a), v.P(h.b)}, false);
    Stroke(cr, 1, 0xc000c0);
  }
  cairo_set_dash(cr, nullptr, 0, 0);
}

void DrawPage(cairo_t* cr, const detail::PdfInput& in, const PlanPage& p) {
  const PatternDoc& d = *in.doc;
  if (p.kind != PlanPage::kLegend) {
    cairo_save(cr);
    cairo_rectangle(cr, p.at.x, p.at.y, p.view1.x - p.view0.x, p.view1.y - p.view0.y);
    cairo_clip(cr);
    cairo_translate(cr, p.at.x - p.view0.x, p.at.y - p.view0.y);
    const View v{p.view0, p.view1, d.layout->outline.height};
    DrawCartoon(cr, d, v);
    DrawCuts(cr, d, v);
    DrawLabels(cr, in, v);
    DrawGrain(cr, d, v);
    DrawWarnings(cr, in, v);
    for (const Shape& s : p.marks) DrawShape(cr, s);
    cairo_restore(cr);
  }
  for (const Shape& s : p.furniture) DrawShape(cr, s);
}

cairo_status_t Append(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

// The PDF's bytes, or false and what failed in cairo's words.
bool Render(const detail::PdfInput& in, std::string* bytes, std::string* error) {
  const PatternDoc& d = *in.doc;
  const PrintPlan& plan = *in.plan;
  std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)> surface(
      cairo_pdf_surface_create_for_stream(Append, bytes, plan.width * kPtPerMm, plan.height * kPtPerMm),
      cairo_surface_destroy);
  cairo_pdf_surface_set_metadata(surface.get(), CAIRO_PDF_METADATA_TITLE, (d.name + " cutting pattern").c_str());
  cairo_pdf_surface_set_metadata(surface.get(), CAIRO_PDF_METADATA_CREATOR, "glassgen " GLASSGEN_VERSION);
  cairo_pdf_surface_set_metadata(surface.get(), CAIRO_PDF_METADATA_CREATE_DATE, kCreateDate);
  {
    std::unique_ptr<cairo_t, decltype(&cairo_destroy)> cr(cairo_create(surface.get()), cairo_destroy);
    cairo_scale(cr.get(), kPtPerMm, kPtPerMm);  // user units are millimetres
    for (const PlanPage& p : plan.pages) {
      DrawPage(cr.get(), in, p);
      cairo_show_page(cr.get());
    }
    if (cairo_status(cr.get()) != CAIRO_STATUS_SUCCESS) {
      *error = std::string("cannot draw the PDF: ") + cairo_status_to_string(cairo_status(cr.get()));
      return false;
    }
  }
  cairo_surface_finish(surface.get());
  if (cairo_surface_status(surface.get()) != CAIRO_STATUS_SUCCESS) {
    *error = std::string("cannot write the PDF: ") + cairo_status_to_string(cairo_surface_status(surface.get()));
    return false;
  }
  return true;
}

// Nothing is thrown across the library boundary.
bool RenderNoThrow(const detail::PdfInput& in, std::string* bytes, std::string* error) {
  try {
    return Render(in, bytes, error);
  } catch (const std::bad_alloc&) {
    *error = "cannot draw the PDF: out of memory";
    return false;
  }
}

const detail::PdfApi kApi{detail::kPdfApiVersion, RenderNoThrow};

}  // namespace
}  // namespace glassgen

extern "C" __attribute__((visibility("default"))) const glassgen::detail::PdfApi* glassgen_pdf_api() {
  return &glassgen::kApi;
}
