// Came geometry (NAME_Came, NAME_Came_Depth) and the window object
// (NAME_Glass, NAME). See came.h for the contract.
#include "came/came.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "util/error.h"
#include "util/format.h"

namespace glassgen {

std::optional<CameRepr> ParseCameRepr(const std::string& s) {
  if (s == "mesh2") return CameRepr::Mesh2;
  if (s == "meshes") return CameRepr::Meshes;
  if (s == "prism") return CameRepr::Prism;
  if (s == "box") return CameRepr::Box;
  return std::nullopt;
}

std::string ToString(CameRepr r) {
  switch (r) {
    case CameRepr::Mesh2: return "mesh2";
    case CameRepr::Meshes: return "meshes";
    case CameRepr::Prism: return "prism";
    case CameRepr::Box: return "box";
  }
  return "?";
}

namespace detail {

LabeledPolygon InsetPerEdge(const Polygon& poly, const std::vector<double>& dist) {
  LabeledPolygon work;
  work.vertices = poly;
  const size_t n = poly.size();
  for (size_t k = 0; k < n; ++k) work.labels.push_back(static_cast<long long>(k));
  for (size_t k = 0; k < n && !work.vertices.empty(); ++k) {
    if (!(dist[k] > 0)) continue;  // edge stays where it is, keeping label k
    Vec2 a = poly[k], b = poly[(k + 1) % n];
    Vec2 e = b - a;
    double len = Length(e);
    if (len == 0) continue;
    Vec2 outward{e.y / len, -e.x / len};
    ClipHalfPlane(work, outward, Dot(outward, a) - dist[k], static_cast<long long>(k), 0.0);
  }
  return work;
}

Vec2 InwardNormal(Vec2 a, Vec2 b) {
  Vec2 e = b - a;
  double len = Length(e);
  return len > 0 ? Vec2{-e.y / len, e.x / len} : Vec2{0, 0};
}

}  // namespace detail

namespace {

double Scale(const Layout& layout) { return std::max(layout.outline.width, layout.outline.height); }

}  // namespace

namespace {

// Triangulates the ring between CCW polygons P and I (I inside P; convex,
// or with curved lines star-shaped about I's centroid) by
// merging their vertices in angular order around a point inside I. Each
// bridge segment joins an outer vertex to an inner one without entering I:
// the angular choice is checked and the other chain advanced when the new
// bridge would cut into I.
// The angles, about the inner ring's centroid c, of the outer ring P (from
// P[0]) and the inner ring I (from the last inner vertex at or before P[0]'s
// angle), each chain made non-decreasing: the two sorted sequences the
// triangulation merges.
struct RingSweep {
  std::vector<double> ao, ai;
  size_t b0 = 0;
  RingSweep(const Polygon& P, const Polygon& I) {
    const size_t n = P.size(), m = I.size();
    const Vec2 c = Centroid(I);
    const double two_pi = 2 * M_PI;
    const double t0 = std::atan2(P[0].y - c.y, P[0].x - c.x);
    auto rel = [&](Vec2 v) {
      double t = std::atan2(v.y - c.y, v.x - c.x) - t0;
      while (t < 0) t += two_pi;
      while (t >= two_pi) t -= two_pi;
      return t;
    };
    // Outer angles from P[0]: increasing from 0 (star-shaped around c).
    ao.resize(n + 1);
    for (size_t k = 0; k < n; ++k) ao[k] = k == 0 ? 0 : rel(P[k]);
    for (size_t k = 1; k < n; ++k) ao[k] = std::max(ao[k], ao[k - 1]);
    ao[n] = two_pi;
    double best = -1;
    for (size_t k = 0; k < m; ++k) {
      const double t = rel(I[k]);
      const double back = t == 0 ? two_pi : t;  // largest angle below 2 pi, i.e. just before P[0]
      if (back > best) best = back, b0 = k;
    }
    ai.resize(m + 1);
    for (size_t q = 0; q <= m; ++q) {
      double t = rel(I[(b0 + q) % m]);
      if (q == 0) t = t == 0 ? 0 : t - two_pi;
      else if (q == m) t = ai[0] + two_pi;
      else if (t < ai[q - 1]) t += two_pi;
      ai[q] = t;
    }
  }
};

// Segment o - I[v] stays out of I's interior: o lies on or right of one of
// the two inner edge lines at that vertex.
bool BridgeOk(const Polygon& I, size_t prev, size_t v, size_t next, Vec2 o) {
  const Vec2 a = I[v], nx = I[next], pv = I[prev];
  const double scale = Length(nx - a) * Length(o - a) + Length(a - pv) * Length(o - a);
  const double tol = 1e-12 * scale;
  return Cross(nx - a, o - a) <= tol || Cross(a - pv, o - a) <= tol;
}

// Ridge-to-flange distance across the facet, for its rounding normals.
double FacetWidth(const CameFacet& f) {
  double w = 0;
  for (size_t k = static_cast<size_t>(f.ridge); k < f.poly.size(); ++k)
    w = std::max(w, std::fabs(Dot(f.inward, f.poly[k] - f.poly[0])));
  return w;
}

void TriangulateRing(const Polygon& P, const Polygon& I, double min_area, std::vector<CameFacet>& out) {
  const size_t n = P.size(), m = I.size();
  const RingSweep sw(P, I);
  const size_t b0 = sw.b0;
  auto at = [&](size_t q) { return (b0 + q) % m; };  // inner chain index -> index in I
  auto bridge_ok = [&](Vec2 o, size_t q) { return BridgeOk(I, at(q + m - 1), at(q), at(q + 1), o); };
  size_t a = 0, q = 0;
  while (a < n || q < m) {
    bool outer_step;
    if (a == n) outer_step = false;
    else if (q == m) outer_step = true;
    else {
      outer_step = sw.ao[a + 1] <= sw.ai[q + 1];
      if (outer_step && !bridge_ok(P[(a + 1) % n], q)) outer_step = false;
      else if (!outer_step && !bridge_ok(P[a % n], q + 1)) outer_step = true;
    }
    CameFacet f;
    if (outer_step) {  // an outer edge and the inner vertex it sees
      const Vec2 p0 = P[a % n], p1 = P[(a + 1) % n];
      f.poly = {p0, p1, I[at(q)]};
      f.from[0] = static_cast<int>(a % n), f.from[1] = static_cast<int>((a + 1) % n);
      f.from[2] = -1 - static_cast<int>(at(q));
      f.ridge = 2;
      f.inward = detail::InwardNormal(p0, p1);
      f.edge = static_cast<int>(a % n);
      ++a;
    } else {  // an inner edge and the outer vertex it sees
      const Vec2 v0 = I[at(q)], v1 = I[at(q + 1)];
      f.poly = {P[a % n], v1, v0};
      f.from[0] = static_cast<int>(a % n);
      f.from[1] = -1 - static_cast<int>(at(q + 1)), f.from[2] = -1 - static_cast<int>(at(q));
      f.ridge = 1;
      f.inward = detail::InwardNormal(v0, v1);
      f.edge = -1;
      ++q;
    }
    if (SignedArea(f.poly) <= min_area) continue;  // zero width (no lead there) or degenerate
    f.width = FacetWidth(f);
    out.push_back(std::move(f));
  }
}

}  // namespace

CameGeometry BuildCame(const Layout& layout, const CameParams& params, const std::vector<Polygon>* insets) {
  CameGeometry geo;
  const Subdivision& sub = layout.subdivision;
  geo.cells.resize(static_cast<size_t>(sub.cell_count()));
  const double face = params.face > 0 ? params.face : 0;
  // The outline carries at least half a came (every piece is leaded all
  // round), as the image layers' lead does: max(border_came, came / 2).
  const double border = face > 0 ? std::max(params.border, face / 2) : 0;
  const double eps = 1e-9 * Scale(layout);       // merge distance for inset vertices
  const double min_area = 1e-3 * eps * Scale(layout);  // facets below this are dropped (zero width)
  // The border came is a band of width B along the whole outline: it also
  // cuts cells that come within B of the outline without touching it.
  const Polygon& outline = layout.outline.polygon;
  std::vector<std::pair<Vec2, double>> band;  // outward normal, offset of each outline edge's inner line
  if (border > 0)
    for (size_t k = 0; k < outline.size(); ++k) {
      Vec2 a = outline[k], e = outline[(k + 1) % outline.size()] - a;
      double len = Length(e);
      if (len == 0) continue;
      Vec2 nrm{e.y / len, -e.x / len};
      band.push_back({nrm, Dot(nrm, a) - border});
    }
  for (size_t id = 0; id < geo.cells.size(); ++id) {
    const CellView c = sub.cell(static_cast<int>(id));
    CameCell& out = geo.cells[id];
    const Polygon P = c.polygon();
    const size_t n = P.size();
    std::vector<double> dist(n);
    for (size_t k = 0; k < n; ++k) dist[k] = c.across(static_cast<int>(k)) == kBorder ? border : face / 2;
    LabeledPolygon in;
    if (insets) {
      in.vertices = (*insets)[id];
    } else {
      in = detail::InsetPerEdge(P, dist);
      for (const auto& [nrm, off] : band) {
        if (in.vertices.empty()) break;
        ClipHalfPlane(in, nrm, off, -1, 0.0);
      }
      MergeShortEdges(in, eps);
    }
    if (in.vertices.size() < 3 || SignedArea(in.vertices) <= min_area) {
      // All lead: a flat fan at ridge height from the centroid.
      Vec2 ctr = Centroid(P);
      for (size_t k = 0; k < n; ++k) {
        CameFacet f;
        f.poly = {P[k], P[(k + 1) % n], ctr};
        f.from[0] = static_cast<int>(k), f.from[1] = static_cast<int>((k + 1) % n), f.from[2] = kCentroid;
        f.ridge = 3;
        f.inward = detail::InwardNormal(P[k], P[(k + 1) % n]);
        f.edge = static_cast<int>(k);
        if (SignedArea(f.poly) > min_area) out.facets.push_back(std::move(f));
      }
    } else {
      out.inset = in.vertices;
      geo.glass_area += SignedArea(out.inset);
      TriangulateRing(P, out.inset, min_area, out.facets);
    }
    for (const CameFacet& f : out.facets) geo.lead_area += SignedArea(f.poly);
    geo.facet_count += out.facets.size();
  }
  return geo;
}

// ---- SDL writers

namespace {

std::string PrismSdl(const Layout& layout, const CameGeometry& geo, const CameParams& p, const detail::SdlNum& num, size_t& objects) {
  const double zr = p.depth / 2;
  std::string s;
  for (size_t id = 0; id < geo.cells.size(); ++id) {
    const CameCell& cc = geo.cells[id];
    if (cc.facets.empty()) continue;
    const Polygon clean = layout.subdivision.cell(static_cast<int>(id)).polygon();
    const size_t count = clean.size() + 1 + (cc.inset.empty() ? 0 : cc.inset.size() + 1);
    s += "  prism { linear_sweep linear_spline ";
    num.Put(s, -zr);
    s += ", ";
    num.Put(s, zr);
    s += ", " + std::to_string(count) + ",\n   ";
    for (Vec2 v : clean) num.Uv(s, v), s += ',';
    num.Uv(s, clean[0]);
    if (!cc.inset.empty()) {
      s += ",\n   ";
      for (Vec2 v : cc.inset) num.Uv(s, v), s += ',';
      num.Uv(s, cc.inset[0]);
    }
    s += "\n    rotate -90*x }\n";
    ++objects;
  }
  return s;
}

std::string BoxSdl(const Layout& layout, const CameParams& p, const detail::SdlNum& num, size_t& objects) {
  const double zr = p.depth / 2, w = p.face, b = p.face > 0 ? std::max(p.border, p.face / 2) : 0;
  std::string s;
  for (CellView c : layout.subdivision.cells()) {
    const int n = c.size();
    for (int k = 0; k < n; ++k) {
      const int nb = c.across(k);
      if (nb != kBorder && nb < c.id()) continue;  // each shared edge once
      Vec2 a = c.vertex(k), e = c.vertex((k + 1) % n) - a;
      double len = Length(e);
      if (len == 0) continue;
      double cs = e.x / len, sn = e.y / len, y0, y1, x0 = 0, x1 = len;
      if (nb == kBorder) {
        if (!(b > 0)) continue;
        y0 = 0, y1 = b;
      } else {
        if (!(w > 0)) continue;
        y0 = -w / 2, y1 = w / 2;
        // Extend into joints, not past the outline.
        if (c.across((k + n - 1) % n) != kBorder) x0 = -w / 2;
        if (c.across((k + 1) % n) != kBorder) x1 = len + w / 2;
      }
      s += "  box { ";
      num.Vec(s, x0, y0, -zr);
      s += ", ";
      num.Vec(s, x1, y1, zr);
      s += " matrix <";
      num.Put(s, cs), s += ',', num.Put(s, sn), s += ",0,";
      num.Put(s, -sn), s += ',', num.Put(s, cs), s += ",0,0,0,1,";
      num.Put(s, a.x), s += ',', num.Put(s, a.y), s += ",0> }\n";
      ++objects;
    }
  }
  return s;
}

}  // namespace

std::string CameObjectSdl(const Layout& layout, const CameGeometry& geo, const CameParams& params, CameRepr repr,
                          const std::string& name) {
  const detail::SdlNum num(layout);
  const std::string tex = "  texture { " + name + "_Came_Texture }\n";
  if (repr == CameRepr::Mesh2) {
    // The mesh's data is in NAME_came.inc (CameDataInc).
    if (geo.facet_count == 0) return "";
    const std::string& n = name;
    return "object {\n  SG_Came_Mesh(" + n + "_Came_Vertices, " + n + "_Came_Normals, " + n + "_Came_Faces, " + n +
           "_Came_Face_Normals)\n" + tex + "}\n";
  }
  if (repr == CameRepr::Meshes) {
    std::string body;
    size_t objects = 0;
    for (size_t id = 0; id < geo.cells.size(); ++id) {
      if (geo.cells[id].facets.empty()) continue;
      body += detail::MeshSdl(layout, geo, params, num, id, id + 1) + "}\n";
      ++objects;
    }
    if (objects == 0) return "";
    return (objects == 1 ? "object {\n" : "union {\n") + body + tex + "}\n";
  }
  size_t objects = 0;
  std::string body = repr == CameRepr::Prism ? PrismSdl(layout, geo, params, num, objects) : BoxSdl(layout, params, num, objects);
  if (objects == 0) return "";
  if (objects == 1) return "object {\n" + body + tex + "}\n";
  return "union {\n" + body + tex + "}\n";
}

// ---- NAME.inc sections and NAME.json's "came"

namespace {

}  // namespace

void WriteCameJson(const CameOptions& o, const CameGeometry* geo, JsonWriter& w) {
  // The dimensions whatever --formats asks; the model's figures (facets,
  // areas) only when NAME.inc has the model.
  const CameParams& p = o.params;
  w.Raw("{").Key("style", false).String(ToString(o.spec.style)).Key("repr").String(ToString(o.repr));
  w.Key("face").Number(p.face).Key("heart").Number(o.spec.heart).Key("border").Number(p.border).Key("depth").Number(p.depth);
  if (o.spec.Foil()) w.Key("joining").String(ToString(o.spec.joining));
  if (geo) {
    w.Key("facets").Int(static_cast<int64_t>(geo->facet_count));
    w.Key("lead_area").Number(geo->lead_area).Key("glass_area").Number(geo->glass_area);
  }
  w.Raw("}");
}

std::string CameInc(const std::string& n, const CameOptions& o, const std::string& object) {
  const CameParams& p = o.params;
  const bool has = !object.empty();
  std::string s;
  if (o.spec.Foil()) {
    s += "// Copper foil: a solder bead over every joint (--joining foil, --came-style " + ToString(o.spec.style) + ",\n";
    s += "// bead " + Shortest(p.face) + " mm wide, " + Shortest(p.depth) + " mm front to back; border came " + Shortest(p.border) +
         " mm).\n";
    s += "// The bead is the ring between each cell and its inset by half the bead width\n";
    s += "// (by the border width on the outline); its ridge at z = -/+ " + n + "_Came_Depth / 2.\n";
  } else {
    s += "// Lead came (--came-style " + ToString(o.spec.style) + ", face " + Shortest(p.face) + " mm, border " + Shortest(p.border) +
         " mm, depth " + Shortest(p.depth) + " mm).\n";
    s += "// The face is the ring between each cell and its inset by half the face width\n";
    s += "// (by the border width on the outline); ridge at z = -/+ " + n + "_Came_Depth / 2.\n";
  }
  s += "#declare " + n + "_Came_Depth = " + Shortest(p.depth) + ";\n";
  s += "#declare " + n + "_Has_Came = " + (has ? "true" : "false") + ";\n";
  s += "#ifndef(" + n + "_Came_Texture) #declare " + n + "_Came_Texture = texture { " +
       (o.spec.Foil() ? "SG_T_Solder" : "SG_T_Lead") + " } #end\n";
  if (has) {
    s += "#include \"" + n + "_came.inc\"  // the came mesh and glass pieces as data\n";
    s += "#declare " + n + "_Came =\n" + object;
  } else {
    s += "// No came geometry: " + std::string(o.spec.style != CameStyle::Geometry ? "--came-style " + ToString(o.spec.style) : "--came 0") +
         " (an invisible, empty-safe placeholder).\n";
    s += "#declare " + n + "_Came = box { <0, 0, 0>, <0, 0, 0> no_image no_shadow no_reflection no_radiosity }\n";
  }
  return s;
}

std::string WindowInc(const Layout& layout, const std::string& n, bool came_data, bool glass_pieces) {
  const detail::SdlNum num(layout);
  const Polygon& outline = layout.outline.polygon;
  std::string g;
  g += "// The glass: one polygon at z = 0 (a single surface filters once; a box would\n";
  g += "// filter twice). " + n + "_Outline is the same polygon untextured (e.g. for\n";
  g += "// SG_Surface in stainedglass.inc), " + n + "_Outline_Points its corners.\n";
  g += "#declare " + n + "_Outline = polygon { " + std::to_string(outline.size() + 1) + ",\n  ";
  for (size_t k = 0; k <= outline.size(); ++k) {
    Vec2 v = outline[k % outline.size()];
    num.Vec(g, v.x, v.y, 0);
    g += k == outline.size() ? "\n" : (k % 6 == 5 ? ",\n  " : ", ");
  }
  g += "}\n";
  g += "#declare " + n + "_Outline_Points = array[" + std::to_string(outline.size()) + "] {\n  ";
  for (size_t k = 0; k < outline.size(); ++k) {
    num.Uv(g, outline[k]);
    g += k + 1 == outline.size() ? "\n" : (k % 8 == 7 ? ",\n  " : ", ");
  }
  g += "}\n";
  g += "// SG_Opening(\"" + n + "\", Depth) cuts the window's opening in a wall.\n";
  g += "SG_Register_Window(\"" + n + "\", " + n + "_Outline_Points)\n";
  g += "#declare " + n + "_Glass = object { " + n + "_Outline texture { " + n + "_Texture } }\n";
  g += "#declare " + n + " = union { object { " + n + "_Glass } object { " + n + "_Came } }\n";
  // The window on a curved surface: the same came and glass, vertex by vertex.
  const std::string size = n + "_Width, " + n + "_Height";
  const std::string uv = "uv_mapping SG_Uv_Texture(" + n + "_Texture, " + size + ")";
  g += "// " + n + "_On_Surface(Surf): the window on a surface of revolution Surf\n";
  g += "// (SG_Revolution in glass_surfaces.inc, which must be included), its centre\n";
  g += "// at the apex; " + std::string(came_data ? "the came follows the surface." : "lead painted.") + "\n";
  g += "#macro " + n + "_On_Surface(Surf)\n";
  if (!came_data) {
    g += "  object { SG_Revolution_Mesh(Surf, SG_Mesh_Rings, SG_Mesh_Meridians) " + uv + " }\n";
  } else {
    g += "  union {\n";
    if (glass_pieces)
      g += "    object { SG_Glass_On_Surface(Surf, " + n + "_Glass_Vertices, " + n + "_Glass_Faces, " + size + ")\n" +
           "      " + uv + " }\n";
    g += "    object { SG_Came_On_Surface(Surf, " + n + "_Came_Vertices, " + n + "_Came_Normals, " + n + "_Came_Faces,\n";
    g += "        " + n + "_Came_Face_Normals, " + size + ") texture { " + n + "_Came_Texture } }\n";
    g += "  }\n";
  }
  g += "#end\n";
  return g;
}

}  // namespace glassgen
