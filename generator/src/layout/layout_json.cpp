#include "layout/layout_json.h"

#include <cmath>
#include <fstream>
#include <sstream>
#include <sys/stat.h>

#include <nlohmann/json.hpp>

#include "util/error.h"

namespace glassgen {

std::string LayoutToJson(const Layout& layout, const LayoutJsonExtras& extras) {
  JsonWriter w;
  const Outline& o = layout.outline;
  const Lattice& l = layout.lattice;
  w.str().reserve(layout.cells.size() * 400 + 4096);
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
  w.Raw(",\n ").Key("lattice", false).Raw("{").Key("cell", false).Point(l.cell_w, l.cell_h);
  w.Key("jitter").Number(l.jitter).Key("seed").Int(static_cast<int64_t>(l.seed));
  w.Key("origin").Raw("[").Int(l.origin_i).Raw(", ").Int(l.origin_j).Raw("]}");
  for (const auto& [key, value] : extras.top_level) w.Raw(",\n ").Key(key.c_str(), false).Raw(value);
  w.Raw(",\n ").Key("cells", false).Raw("[");
  for (size_t id = 0; id < layout.cells.size(); ++id) {
    const Cell& c = layout.cells[id];
    w.Raw(id ? ",\n  {" : "\n  {").Key("id", false).Int(static_cast<int64_t>(id));
    w.Key("lattice").Raw("[").Int(l.origin_i + c.i).Raw(", ").Int(l.origin_j + c.j).Raw("]");
    w.Key("site").Point(c.site.x, c.site.y);
    w.Key("polygon").Raw("[");
    for (size_t k = 0; k < c.polygon.size(); ++k) {
      if (k) w.Raw(", ");
      w.Point(c.polygon[k].x, c.polygon[k].y);
    }
    w.Raw("]").Key("area").Number(c.area).Key("neighbors").Raw("[");
    for (size_t k = 0; k < c.neighbors.size(); ++k) {
      if (k) w.Raw(", ");
      w.Int(c.neighbors[k]);
    }
    w.Raw("]").Key("edge_neighbors").Raw("[");
    for (size_t k = 0; k < c.edge_neighbors.size(); ++k) {
      if (k) w.Raw(", ");
      w.Int(c.edge_neighbors[k]);
    }
    w.Raw("]");
    if (extras.per_cell) extras.per_cell(static_cast<int>(id), w);
    w.Raw("}");
  }
  w.Raw("\n]}\n");
  return std::move(w.str());
}

namespace {

Polygon ReadPolygon(const nlohmann::json& j) {
  Polygon p;
  for (const auto& v : j) p.push_back({v.at(0).get<double>(), v.at(1).get<double>()});
  return p;
}

}  // namespace

Layout ReadLayoutJson(const std::string& path) {
  struct stat st;
  if (stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode)) throw InputError(path + ": is a directory, not a layout file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open layout file");
  std::stringstream ss;
  ss << in.rdbuf();
  return ParseLayoutJson(ss.str(), path);
}

Layout ParseLayoutJson(const std::string& text, const std::string& path) {
  Layout layout;
  try {
    auto j = nlohmann::json::parse(text);
    if (j.at("format").get<std::string>() != "glassgen-layout")
      throw InputError(path + ": not a glassgen layout (format is not \"glassgen-layout\")");
    if (j.at("version").get<int>() != 1)
      throw InputError(path + ": unsupported layout version " + j.at("version").dump());
    const auto& win = j.at("window");
    auto kind = ParseOutlineKind(win.at("outline").get<std::string>());
    if (!kind) throw InputError(path + ": unknown outline " + win.at("outline").dump());
    layout.outline.kind = *kind;
    layout.outline.width = win.at("width").get<double>();
    layout.outline.height = win.at("height").get<double>();
    layout.outline.polygon = ReadPolygon(win.at("polygon"));
    const double kMaxMm = 1e7;  // as `glassgen window --size`
    if (!(layout.outline.width > 0 && layout.outline.width <= kMaxMm && layout.outline.height > 0 &&
          layout.outline.height <= kMaxMm))
      throw InputError(path + ": window width and height must be positive and at most 1e7 mm");
    for (Vec2 v : layout.outline.polygon)
      if (!(std::isfinite(v.x) && std::isfinite(v.y)))
        throw InputError(path + ": window polygon has a non-finite vertex");
    const auto& lat = j.at("lattice");
    layout.lattice.cell_w = lat.at("cell").at(0).get<double>();
    layout.lattice.cell_h = lat.at("cell").at(1).get<double>();
    layout.lattice.jitter = lat.at("jitter").get<double>();
    layout.lattice.seed = lat.at("seed").get<uint64_t>();
    layout.lattice.origin_i = lat.at("origin").at(0).get<int64_t>();
    layout.lattice.origin_j = lat.at("origin").at(1).get<int64_t>();
    if (!(layout.lattice.cell_w > 0) || !(layout.lattice.cell_h > 0) || !(layout.lattice.jitter >= 0) ||
        !(layout.lattice.jitter <= 1) || !(layout.lattice.cell_w <= kMaxMm) || !(layout.lattice.cell_h <= kMaxMm))
      throw InputError(path + ": lattice cell must be positive (at most 1e7 mm) and jitter in [0, 1]");
    const int64_t kMaxOrigin = int64_t(1) << 60;
    for (int64_t v : {layout.lattice.origin_i, layout.lattice.origin_j})
      if (v > kMaxOrigin || v < -kMaxOrigin) throw InputError(path + ": lattice origin beyond 2^60 in magnitude");
    if (layout.outline.polygon.size() < 3 || !IsConvexCcw(layout.outline.polygon))
      throw InputError(path + ": window polygon must be convex and counter-clockwise");
    for (const auto& jc : j.at("cells")) {
      Cell c;
      // Window-relative index, without signed overflow for hostile files.
      const int64_t ai = jc.at("lattice").at(0).get<int64_t>(), aj = jc.at("lattice").at(1).get<int64_t>();
      if (ai > kMaxOrigin * 2 || ai < -kMaxOrigin * 2 || aj > kMaxOrigin * 2 || aj < -kMaxOrigin * 2)
        throw InputError(path + ": cell " + std::to_string(layout.cells.size()) + ": lattice index out of range");
      c.i = ai - layout.lattice.origin_i;
      c.j = aj - layout.lattice.origin_j;
      c.site = {jc.at("site").at(0).get<double>(), jc.at("site").at(1).get<double>()};
      c.polygon = ReadPolygon(jc.at("polygon"));
      c.area = jc.at("area").get<double>();
      c.neighbors = jc.at("neighbors").get<std::vector<int>>();
      if (jc.contains("edge_neighbors")) c.edge_neighbors = jc.at("edge_neighbors").get<std::vector<int>>();
      for (Vec2 v : c.polygon)
        if (!(std::isfinite(v.x) && std::isfinite(v.y)))
          throw InputError(path + ": cell " + std::to_string(layout.cells.size()) + ": non-finite polygon vertex");
      if (!(std::isfinite(c.site.x) && std::isfinite(c.site.y)))
        throw InputError(path + ": cell " + std::to_string(layout.cells.size()) + ": non-finite site");
      layout.cells.push_back(std::move(c));
    }
    // Ids refer to cells of this file.
    const int n = static_cast<int>(layout.cells.size());
    for (size_t id = 0; id < layout.cells.size(); ++id) {
      for (int k : layout.cells[id].neighbors)
        if (k < 0 || k >= n) throw InputError(path + ": cell " + std::to_string(id) + ": neighbour id " + std::to_string(k) + " out of range");
      for (int k : layout.cells[id].edge_neighbors)
        if (k != kBorder && (k < 0 || k >= n))
          throw InputError(path + ": cell " + std::to_string(id) + ": edge neighbour id " + std::to_string(k) + " out of range");
    }
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path + ": malformed layout: " + e.what());
  }
  return layout;
}

}  // namespace glassgen
