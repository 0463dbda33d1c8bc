// Reading NAME.json (layout_json.h): nlohmann::json, the costliest code of
// the build to compile, kept apart from the writer so it alone builds at
// -O1 (generator/src/CMakeLists.txt); it runs once per `glassgen verify`.
#include "layout_json/layout_json.h"

#include <cmath>
#include <fstream>
#include <sstream>
#include <sys/stat.h>

#include <nlohmann/json.hpp>

#include "util/error.h"

namespace glassgen {

namespace {

Polygon ReadPolygon(const nlohmann::json& j) {
  Polygon p;
  for (const auto& v : j) p.push_back({v.at(0).get<double>(), v.at(1).get<double>()});
  return p;
}

// The lattice block in sites mode: the sites, finite and inside 1e7 mm.
void ReadSites(const nlohmann::json& lat, const std::string& path, Layout& layout) {
  layout.lattice.seed = lat.at("seed").get<uint64_t>();
  layout.sites = ReadPolygon(lat.at("sites"));
  if (layout.sites.empty()) throw InputError(path + ": sites mode without sites");
  for (Vec2 s : layout.sites)
    if (!(std::isfinite(s.x) && std::isfinite(s.y) && std::fabs(s.x) <= 1e7 && std::fabs(s.y) <= 1e7))
      throw InputError(path + ": a site is not finite or beyond 1e7 mm");
  // The mean spacing stands in for the lattice cell (budgets, noise scales).
  const double spacing = std::sqrt(layout.outline.Area() / static_cast<double>(layout.sites.size()));
  if (spacing > 0) layout.lattice.cell_w = layout.lattice.cell_h = spacing;
}

// lattice.moved: [i, j, u, v] rows, each offset in [0, 1)^2 on the 2^-48 grid, each index once.
void ReadMoved(const nlohmann::json& moved, const std::string& path, Lattice& l) {
  const int64_t kMaxIndex = int64_t(1) << 61;
  for (const auto& m : moved) {
    if (m.size() != 4) throw InputError(path + ": lattice.moved: each entry is [i, j, u, v]");
    const int64_t i = m.at(0).get<int64_t>(), j = m.at(1).get<int64_t>();
    if (i > kMaxIndex || i < -kMaxIndex || j > kMaxIndex || j < -kMaxIndex)
      throw InputError(path + ": lattice.moved: index out of range");
    const Vec2 u{m.at(2).get<double>(), m.at(3).get<double>()};
    if (!Lattice::ValidOffset(u))
      throw InputError(path + ": lattice.moved: offset of site [" + std::to_string(i) + ", " + std::to_string(j) +
                       "] is not in [0, 1) on the 2^-48 grid");
    if (!l.moved.emplace(std::make_pair(i - l.origin_i, j - l.origin_j), u).second)
      throw InputError(path + ": lattice.moved: site [" + std::to_string(i) + ", " + std::to_string(j) + "] twice");
  }
}

std::string CellError(const std::string& path, size_t id, const std::string& why) {
  return path + ": cell " + std::to_string(id) + ": " + why;
}

bool Finite(Vec2 v) { return std::isfinite(v.x) && std::isfinite(v.y); }

// One cell's ring: the file's shared vertex ids when it has them (checked
// against the polygon bit for bit), else fresh vertices (older files).
void ReadRing(const nlohmann::json& jc, const std::vector<Vec2>& table, size_t id, const std::string& path,
              Subdivision& s) {
  const Polygon poly = ReadPolygon(jc.at("polygon"));
  for (Vec2 v : poly)
    if (!Finite(v)) throw InputError(CellError(path, id, "non-finite polygon vertex"));
  if (jc.contains("ring")) {
    const auto ring = jc.at("ring").get<std::vector<int64_t>>();
    if (ring.size() != poly.size()) throw InputError(CellError(path, id, "ring and polygon differ in length"));
    for (size_t k = 0; k < ring.size(); ++k) {
      if (ring[k] < 0 || ring[k] >= static_cast<int64_t>(table.size()))
        throw InputError(CellError(path, id, "ring vertex id " + std::to_string(ring[k]) + " out of range"));
      if (!(table[static_cast<size_t>(ring[k])] == poly[k]))
        throw InputError(CellError(path, id, "polygon vertex " + std::to_string(k) + " is not vertices[ring[k]]"));
      s.ring.push_back(static_cast<int32_t>(ring[k]));
    }
  } else {
    for (Vec2 v : poly) {
      s.ring.push_back(static_cast<int32_t>(s.vertices.size()));
      s.vertices.push_back(v);
    }
  }
  std::vector<int> en(poly.size(), kBorder);
  if (jc.contains("edge_neighbors")) en = jc.at("edge_neighbors").get<std::vector<int>>();
  if (en.size() != poly.size()) throw InputError(CellError(path, id, "edge_neighbors and polygon differ in length"));
  s.across.insert(s.across.end(), en.begin(), en.end());
  s.ring_begin.push_back(static_cast<int32_t>(s.ring.size()));
}

// --lines curved: "curves" and each cell's "edge_curves". Every curve must
// lie on an edge of the two cells it names, run from "from" to "to" along
// the first one's ring and backwards along the second's (its twin), and be
// named by exactly those two half-edges; joints finite, one fewer than the
// bulges, each bulge within a half circle (|b| <= 1).
void ReadCurves(const nlohmann::json& j, const std::string& path, Subdivision& s) {
  const auto& jcurves = j.at("curves");
  const auto& jcells = j.at("cells");
  s.edge_curve.assign(s.ring.size(), -1);
  for (int c = 0; c < s.cell_count(); ++c) {
    const auto& jc = jcells.at(static_cast<size_t>(c));
    if (!jc.contains("edge_curves")) throw InputError(CellError(path, static_cast<size_t>(c), "no \"edge_curves\" in a curved layout"));
    const auto ec = jc.at("edge_curves").get<std::vector<int64_t>>();
    if (ec.size() != static_cast<size_t>(s.cell(c).size()))
      throw InputError(CellError(path, static_cast<size_t>(c), "edge_curves and polygon differ in length"));
    for (size_t k = 0; k < ec.size(); ++k) {
      if (ec[k] < -1 || ec[k] >= static_cast<int64_t>(jcurves.size()))
        throw InputError(CellError(path, static_cast<size_t>(c), "edge curve id " + std::to_string(ec[k]) + " out of range"));
      s.edge_curve[static_cast<size_t>(s.ring_begin[static_cast<size_t>(c)]) + k] = static_cast<int32_t>(ec[k]);
    }
  }
  for (size_t k = 0; k < jcurves.size(); ++k) {
    const auto& jk = jcurves[k];
    auto bad = [&](const std::string& why) { return InputError(path + ": curve " + std::to_string(k) + ": " + why); };
    const auto cells = jk.at("cells").get<std::vector<int64_t>>();
    if (cells.size() != 2 || cells[0] < 0 || cells[0] >= s.cell_count()) throw bad("\"cells\" must name its two cells");
    const int64_t from = jk.at("from").get<int64_t>(), to = jk.at("to").get<int64_t>();
    const CellView c = s.cell(static_cast<int>(cells[0]));
    int owner = -1;
    for (int e = 0; e < c.size(); ++e)
      if (s.edge_curve[static_cast<size_t>(c.half_edge(e))] == static_cast<int32_t>(k) && c.vertex_id(e) == from &&
          c.vertex_id((e + 1) % c.size()) == to)
        owner = c.half_edge(e);
    if (owner < 0) throw bad("no edge of cell " + std::to_string(cells[0]) + " runs from vertex " + std::to_string(from) +
                             " to " + std::to_string(to) + " with this curve");
    const int twin = s.twin[static_cast<size_t>(owner)];
    if (twin < 0 || s.across[static_cast<size_t>(owner)] != cells[1] || s.edge_curve[static_cast<size_t>(twin)] != static_cast<int32_t>(k))
      throw bad("cell " + std::to_string(cells[1]) + " does not run it backwards on the same edge");
    const Polygon joints = ReadPolygon(jk.at("joints"));
    const auto bulges = jk.at("bulges").get<std::vector<double>>();
    if (bulges.size() != joints.size() + 1) throw bad("needs one more bulge than joints");
    for (Vec2 p : joints)
      if (!Finite(p)) throw bad("a joint is not finite");
    for (double b : bulges)
      if (!(std::fabs(b) <= 1)) throw bad("a bulge is not finite or beyond a half circle (|b| > 1)");
    s.curve_owner.push_back(owner);
    s.curve_bulge.insert(s.curve_bulge.end(), bulges.begin(), bulges.end());
    s.curve_joint.insert(s.curve_joint.end(), joints.begin(), joints.end());
    s.curve_begin.push_back(static_cast<int32_t>(s.curve_bulge.size()));
  }
  // Each curve on exactly its two half-edges.
  std::vector<int> uses(jcurves.size(), 0);
  for (int32_t id : s.edge_curve)
    if (id >= 0) ++uses[static_cast<size_t>(id)];
  for (size_t k = 0; k < uses.size(); ++k)
    if (uses[k] != 2) throw InputError(path + ": curve " + std::to_string(k) + ": named by " + std::to_string(uses[k]) +
                                       " ring edges, not its edge's two");
  if (jcurves.empty()) ClearCurves(s);
}

Subdivision ReadCells(const nlohmann::json& j, const Lattice& lattice, const std::string& path) {
  Subdivision s;
  std::vector<Vec2> table;
  if (j.contains("vertices")) table = ReadPolygon(j.at("vertices"));
  for (Vec2 v : table)
    if (!Finite(v)) throw InputError(path + ": non-finite vertex in \"vertices\"");
  s.vertices = table;
  const int64_t kMaxIndex = int64_t(1) << 61;
  for (const auto& jc : j.at("cells")) {
    const size_t id = s.sites.size();
    // Window-relative index, without signed overflow for hostile files.
    const int64_t ai = jc.at("lattice").at(0).get<int64_t>(), aj = jc.at("lattice").at(1).get<int64_t>();
    if (ai > kMaxIndex || ai < -kMaxIndex || aj > kMaxIndex || aj < -kMaxIndex)
      throw InputError(CellError(path, id, "lattice index out of range"));
    const int64_t ri = ai - lattice.origin_i, rj = aj - lattice.origin_j;  // window-relative: CellIndex's 32 bits
    if (ri > INT32_MAX || ri < INT32_MIN || rj > INT32_MAX || rj < INT32_MIN)
      throw InputError(CellError(path, id, "lattice index out of range"));
    s.index.push_back({static_cast<int32_t>(ri), static_cast<int32_t>(rj)});
    const Vec2 site{jc.at("site").at(0).get<double>(), jc.at("site").at(1).get<double>()};
    if (!Finite(site)) throw InputError(CellError(path, id, "non-finite site"));
    s.sites.push_back(site);
    s.areas.push_back(jc.at("area").get<double>());
    const auto neighbors = jc.at("neighbors").get<std::vector<int>>();
    for (int k : neighbors)
      if (k < 0 || static_cast<size_t>(k) >= j.at("cells").size()) throw InputError(CellError(path, id, "neighbour id " + std::to_string(k) + " out of range"));
    ReadRing(jc, table, id, path, s);
    // "neighbors" repeats what "edge_neighbors" says; a file where they differ is not a layout.
    if (jc.contains("edge_neighbors") && s.cell(static_cast<int>(id)).Neighbors() != neighbors)
      throw InputError(CellError(path, id, "\"neighbors\" disagrees with \"edge_neighbors\""));
  }
  // Ids refer to cells of this file.
  const int n = s.cell_count();
  for (int c = 0; c < n; ++c)
    for (int k = 0; k < s.cell(c).size(); ++k) {
      const int nb = s.cell(c).across(k);
      if (nb != kBorder && (nb < 0 || nb >= n || nb == c))
        throw InputError(CellError(path, static_cast<size_t>(c), "edge neighbour id " + std::to_string(nb) + " out of range"));
    }
  LinkTwins(s);
  if (j.contains("curves")) ReadCurves(j, path, s);
  return s;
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
    const int64_t kMaxOrigin = int64_t(1) << 60;
    const auto& lat = j.at("lattice");
    if (lat.contains("mode") && lat.at("mode").get<std::string>() == "sites") {
      ReadSites(lat, path, layout);
    } else {
    layout.lattice.cell_w = lat.at("cell").at(0).get<double>();
    layout.lattice.cell_h = lat.at("cell").at(1).get<double>();
    layout.lattice.jitter = lat.at("jitter").get<double>();
    layout.lattice.seed = lat.at("seed").get<uint64_t>();
    layout.lattice.origin_i = lat.at("origin").at(0).get<int64_t>();
    layout.lattice.origin_j = lat.at("origin").at(1).get<int64_t>();
    if (!(layout.lattice.cell_w > 0) || !(layout.lattice.cell_h > 0) || !(layout.lattice.jitter >= 0) ||
        !(layout.lattice.jitter <= 1) || !(layout.lattice.cell_w <= kMaxMm) || !(layout.lattice.cell_h <= kMaxMm))
      throw InputError(path + ": lattice cell must be positive (at most 1e7 mm) and jitter in [0, 1]");
    for (int64_t v : {layout.lattice.origin_i, layout.lattice.origin_j})
      if (v > kMaxOrigin || v < -kMaxOrigin) throw InputError(path + ": lattice origin beyond 2^60 in magnitude");
    if (lat.contains("moved")) ReadMoved(lat.at("moved"), path, layout.lattice);
    }
    if (layout.outline.polygon.size() < 3 || !IsConvexCcw(layout.outline.polygon))
      throw InputError(path + ": window polygon must be convex and counter-clockwise");
    layout.subdivision = ReadCells(j, layout.lattice, path);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path + ": malformed layout: " + e.what());
  }
  return layout;
}

}  // namespace glassgen
