// Writing NAME.json (layout_json.h), streamed; the reader is layout_json_read.cpp.
#include "layout_json/layout_json.h"

#include <algorithm>

namespace glassgen {

namespace {

// --lines curved: each curved edge once. Curve k runs along cells[0]'s ring
// from vertex "from" to "to" (cells[1]'s ring runs it backwards), through
// "joints", one arc per bulge (tan of a quarter of its signed sweep,
// counter-clockwise positive; DXF's convention).
void WriteCurves(const Subdivision& sub, JsonWriter& w) {
  w.Raw(",\n ").Key("curves", false).Raw("[");
  for (int k = 0; k < sub.curve_count(); ++k) {
    const int h = sub.curve_owner[static_cast<size_t>(k)];
    const int cell = static_cast<int>(std::upper_bound(sub.ring_begin.begin(), sub.ring_begin.end(), h) -
                                      sub.ring_begin.begin()) - 1;
    w.Raw(k ? ",\n  {" : "\n  {").Key("cells", false).Raw("[").Int(cell).Raw(", ");
    w.Int(sub.across[static_cast<size_t>(h)]).Raw("]");
    w.Key("from").Int(sub.ring[static_cast<size_t>(h)]).Key("to").Int(sub.ring[static_cast<size_t>(sub.Next(cell, h))]);
    const int32_t q0 = sub.curve_begin[static_cast<size_t>(k)], q1 = sub.curve_begin[static_cast<size_t>(k) + 1];
    w.Key("joints").Raw("[");
    for (int32_t q = q0; q + 1 < q1; ++q) {
      const Vec2 j = sub.curve_joint[static_cast<size_t>(q - k)];
      if (q > q0) w.Raw(", ");
      w.Point(j.x, j.y);
    }
    w.Raw("]").Key("bulges").Raw("[");
    for (int32_t q = q0; q < q1; ++q) {
      if (q > q0) w.Raw(", ");
      w.Number(sub.curve_bulge[static_cast<size_t>(q)]);
    }
    w.Raw("]}");
    w.Spill();
  }
  w.Raw("]");
}

}  // namespace

std::string LayoutToJson(const Layout& layout, const LayoutJsonExtras& extras) {
  JsonWriter w;
  w.str().reserve(static_cast<size_t>(layout.subdivision.cell_count()) * 440 + 4096);
  WriteLayoutJson(layout, extras, w);
  return std::move(w.str());
}

void WriteLayoutJson(const Layout& layout, const LayoutJsonExtras& extras, JsonWriter& w) {
  const Outline& o = layout.outline;
  const Lattice& l = layout.lattice;
  w.Raw("{").Key("format", false).String("glassgen-layout");
  w.Key("version").Int(1).Key("units").String("mm");
  w.Raw(",\n ").Key("window", false).Raw("{").Key("outline", false).String(ToString(o.kind));
  w.Key("width").Number(o.width).Key("height").Number(o.height).Key("area").Number(o.Area());
  w.Key("polygon").Raw("[");
  for (size_t k = 0; k < o.polygon.size(); ++k) {
    if (k) w.Raw(", ");
    w.Point(o.polygon[k].x, o.polygon[k].y);
  }
  w.Raw("]}");
  if (layout.sites.empty()) {
    w.Raw(",\n ").Key("lattice", false).Raw("{").Key("cell", false).Point(l.cell_w, l.cell_h);
    w.Key("jitter").Number(l.jitter).Key("seed").Int(static_cast<int64_t>(l.seed));
    w.Key("origin").Raw("[").Int(l.origin_i).Raw(", ").Int(l.origin_j).Raw("]");
    // --fix-small nudge: [i, j, u, v] per moved site (absolute index, offset in its cell), in index order.
    if (!l.moved.empty()) {
      w.Key("moved").Raw("[");
      bool first = true;
      for (const auto& [ij, u] : l.moved) {
        w.Raw(first ? "[" : ", [").Int(l.origin_i + ij.first).Raw(", ").Int(l.origin_j + ij.second);
        w.Raw(", ").Number(u.x).Raw(", ").Number(u.y).Raw("]");
        first = false;
      }
      w.Raw("]");
    }
    w.Raw("}");
  } else {
    // Sites mode: the cells' own sites, every one (a cell's "lattice" is [k, 0], its site's index).
    w.Raw(",\n ").Key("lattice", false).Raw("{").Key("mode", false).String("sites");
    w.Key("seed").Int(static_cast<int64_t>(l.seed)).Key("sites").Raw("[");
    for (size_t k = 0; k < layout.sites.size(); ++k) {
      if (k) w.Raw(", ");
      w.Point(layout.sites[k].x, layout.sites[k].y);
    }
    w.Raw("]}");
  }
  for (const JsonSection& section : extras.top_level) {
    w.Raw(",\n ").Key(section.key.c_str(), false);
    section.write(w);
  }
  const Subdivision& sub = layout.subdivision;
  // The shared vertex table; each cell's ring indexes it, and its polygon
  // repeats the same doubles (polygon[k] == vertices[ring[k]]).
  w.Raw(",\n ").Key("vertices", false).Raw("[");
  for (int v = 0; v < sub.vertex_count(); ++v) {
    if (v) w.Raw(v % 4 ? ", " : ",\n  ");
    w.Point(sub.vertices[static_cast<size_t>(v)].x, sub.vertices[static_cast<size_t>(v)].y);
    w.Spill();
  }
  w.Raw("]");
  if (sub.curved()) WriteCurves(sub, w);
  const std::vector<double> curved_areas = CurvedAreas(sub);
  w.Raw(",\n ").Key("cells", false).Raw("[");
  for (CellView c : sub.cells()) {
    const int id = c.id();
    w.Raw(id ? ",\n  {" : "\n  {").Key("id", false).Int(id);
    w.Key("lattice").Raw("[").Int(l.origin_i + c.index().i).Raw(", ").Int(l.origin_j + c.index().j).Raw("]");
    w.Key("site").Point(c.site().x, c.site().y);
    w.Key("polygon").Raw("[");
    for (int k = 0; k < c.size(); ++k) {
      if (k) w.Raw(", ");
      w.Point(c.vertex(k).x, c.vertex(k).y);
    }
    w.Raw("]").Key("ring").Raw("[");
    for (int k = 0; k < c.size(); ++k) {
      if (k) w.Raw(", ");
      w.Int(c.vertex_id(k));
    }
    w.Raw("]").Key("area").Number(c.area()).Key("neighbors").Raw("[");
    const std::vector<int> nb = c.Neighbors();
    for (size_t k = 0; k < nb.size(); ++k) {
      if (k) w.Raw(", ");
      w.Int(nb[k]);
    }
    w.Raw("]").Key("edge_neighbors").Raw("[");
    for (int k = 0; k < c.size(); ++k) {
      if (k) w.Raw(", ");
      w.Int(c.across(k));
    }
    w.Raw("]");
    if (sub.curved()) {
      w.Key("edge_curves").Raw("[");
      for (int k = 0; k < c.size(); ++k) {
        if (k) w.Raw(", ");
        w.Int(sub.edge_curve[static_cast<size_t>(c.half_edge(k))]);
      }
      w.Raw("]").Key("curved_area").Number(curved_areas[static_cast<size_t>(id)]);
    }
    if (extras.per_cell) extras.per_cell(id, w);
    w.Raw("}");
    w.Spill();
  }
  w.Raw("\n]}\n");
  w.Flush();
}

}  // namespace glassgen
