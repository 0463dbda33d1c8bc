// NAME_came.inc: the came mesh and the glass pieces as SDL arrays (came.h).
// Data only: NAME.inc builds the flat NAME_Came from it with stainedglass.inc's
// SG_Came_Mesh, and NAME_On_Surface maps the same arrays onto a curved
// surface (glass_surfaces.inc), so the flat and the curved window are one
// model.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

#include "came/came.h"

#include <array>
#include "util/format.h"

namespace glassgen {

namespace detail {

SdlNum::SdlNum(const Layout& layout) {
  double step = 1e-6 * std::max(1e-300, std::min(layout.lattice.cell_w, layout.lattice.cell_h));
  decimals = std::clamp(static_cast<int>(std::ceil(-std::log10(step))), 2, 12);
}

void SdlNum::Put(std::string& s, double v) const { AppendTrimmedFixed(s, v, decimals); }

void SdlNum::Vec(std::string& s, double x, double y, double z) const {
  s += '<';
  Put(s, x);
  s += ',';
  Put(s, y);
  s += ',';
  Put(s, z);
  s += '>';
}

void SdlNum::Uv(std::string& s, Vec2 p) const {
  s += '<';
  Put(s, p.x);
  s += ',';
  Put(s, p.y);
  s += '>';
}

size_t MeshListSize(const CameMesh& m, MeshList list) {
  return list == MeshList::Vertices ? m.vertices.size() : list == MeshList::Normals ? m.normals.size() : m.faces.size();
}

void AppendMeshList(std::string& s, const CameMesh& m, MeshList list, const SdlNum& num) {
  const size_t count = MeshListSize(m, list);
  for (size_t k = 0; k < count; ++k) {
    char buf[96];
    switch (list) {
      case MeshList::Vertices: num.Vec(s, m.vertices[k].x, m.vertices[k].y, m.vertices[k].z); break;
      case MeshList::Normals:
        std::snprintf(buf, sizeof buf, "<%.6f,%.6f,%.6f>", m.normals[k].x, m.normals[k].y, m.normals[k].z);
        s += buf;
        break;
      case MeshList::Faces:
      case MeshList::FaceNormals: {
        const size_t* i = list == MeshList::Faces ? m.faces[k].v : m.faces[k].n;
        std::snprintf(buf, sizeof buf, "<%zu,%zu,%zu>", i[0], i[1], i[2]);
        s += buf;
        break;
      }
    }
    s += k + 1 == count ? "\n" : ",\n";
  }
}

}  // namespace detail

namespace {

std::string ArrayHead(const std::string& id, size_t count) {
  return "#declare " + id + " = array[" + std::to_string(count) + "] {\n";
}

// Ear clipping of a simple CCW polygon: n - 2 triangles of vertex indices.
std::vector<std::array<size_t, 3>> EarClip(const Polygon& p) {
  std::vector<size_t> idx(p.size());
  for (size_t k = 0; k < idx.size(); ++k) idx[k] = k;
  std::vector<std::array<size_t, 3>> out;
  auto inside = [](Vec2 a, Vec2 b, Vec2 c, Vec2 q) {
    return Cross(b - a, q - a) > 0 && Cross(c - b, q - b) > 0 && Cross(a - c, q - c) > 0;
  };
  while (idx.size() > 3) {
    const size_t m = idx.size();
    size_t ear = m;
    for (size_t i = 0; i < m && ear == m; ++i) {
      const Vec2 a = p[idx[(i + m - 1) % m]], b = p[idx[i]], c = p[idx[(i + 1) % m]];
      if (!(Cross(b - a, c - b) > 0)) continue;  // reflex or flat: no ear
      bool empty = true;
      for (size_t j = 0; j < m && empty; ++j)
        if (j != i && j != (i + 1) % m && j != (i + m - 1) % m) empty = !inside(a, b, c, p[idx[j]]);
      if (empty) ear = i;
    }
    if (ear == m) ear = 0;  // degenerate (collinear runs): cut anyway
    out.push_back({idx[(ear + m - 1) % m], idx[ear], idx[(ear + 1) % m]});
    idx.erase(idx.begin() + static_cast<std::ptrdiff_t>(ear));
  }
  if (idx.size() == 3) out.push_back({idx[0], idx[1], idx[2]});
  return out;
}

}  // namespace

std::string CameDataInc(const Layout& layout, const CameGeometry& geo, const CameParams& params,
                        const std::string& n) {
  const detail::SdlNum num(layout);
  const CameMesh m = BuildCameMesh(layout, geo, params, 0, geo.cells.size());
  // The glass pieces: each cell's inset as a fan from its first vertex when
  // convex, else (curved lines) cut into ears.
  std::vector<Vec2> gv;
  std::vector<size_t> gf;
  for (const CameCell& cc : geo.cells) {
    const size_t base = gv.size(), k = cc.inset.size();
    gv.insert(gv.end(), cc.inset.begin(), cc.inset.end());
    if (IsConvexCcw(cc.inset, 1e-12)) {
      for (size_t q = 1; q + 1 < k; ++q) gf.insert(gf.end(), {base, base + q, base + q + 1});
      continue;
    }
    for (const auto& t : EarClip(cc.inset)) gf.insert(gf.end(), {base + t[0], base + t[1], base + t[2]});
  }
  std::string s;
  s += "// " + n + "_came.inc: the came and glass pieces of window " + n + " as data, included\n";
  s += "// by " + n + ".inc (millimetres, the window's frame; came heights in z, the\n";
  s += "// front ridge at -" + n + "_Came_Depth / 2; glass pieces at z = 0).\n";
  s += "// Contents:\n";
  s += "//   " + n + "_Came_Vertices, " + n + "_Came_Normals   came mesh points <x, y, z> and normals\n";
  s += "//   " + n + "_Came_Faces, " + n + "_Came_Face_Normals  per triangle: point and normal indices\n";
  s += "//   " + n + "_Glass_Vertices, " + n + "_Glass_Faces   glass pieces: points <x, y>, triangles\n";
  using detail::MeshList;
  const std::pair<const char*, MeshList> lists[] = {{"_Came_Vertices", MeshList::Vertices},
                                                    {"_Came_Normals", MeshList::Normals},
                                                    {"_Came_Faces", MeshList::Faces},
                                                    {"_Came_Face_Normals", MeshList::FaceNormals}};
  for (const auto& [id, list] : lists) {
    s += ArrayHead(n + id, detail::MeshListSize(m, list));
    detail::AppendMeshList(s, m, list, num);
    s += "}\n";
  }
  if (!gf.empty()) {
    s += ArrayHead(n + "_Glass_Vertices", gv.size());
    for (size_t k = 0; k < gv.size(); ++k) num.Uv(s, gv[k]), s += k + 1 == gv.size() ? "\n" : ",\n";
    s += "}\n" + ArrayHead(n + "_Glass_Faces", gf.size() / 3);
    for (size_t k = 0; k < gf.size(); k += 3) {
      char buf[80];
      std::snprintf(buf, sizeof buf, "<%zu,%zu,%zu>%s\n", gf[k], gf[k + 1], gf[k + 2], k + 3 == gf.size() ? "" : ",");
      s += buf;
    }
    s += "}\n";
  }
  return s;
}

}  // namespace glassgen
