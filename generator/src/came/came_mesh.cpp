// The came as one triangle mesh (came.h's CameMesh): BuildCameMesh, which
// NAME_came.inc's mesh arrays (came_data.cpp) and the per-cell mesh2 objects
// of --came-repr meshes are written from, and the mesh2 SDL of the latter.
#include <cmath>
#include <string>
#include <utility>

#include "came/came.h"

namespace glassgen {

namespace {

// The came mesh under construction. Vertices are named, not matched: a cell's
// ring vertex by its subdivision id (so neighbouring cells' facets share it
// and the mesh is watertight by construction), inset vertices and the
// centroid per cell; each at one of four heights.
class Mesh {
 public:
  Mesh(const Layout& layout, const CameParams& p)
      : sub_(layout.subdivision), zr_(p.depth / 2), zf_(p.depth / 2 * (1 - kFlangeDrop)), rounding_(p.rounding),
        ring_slot_(2 * static_cast<size_t>(layout.subdivision.vertex_count()), -1) {}

  void AddCell(int id, const CameCell& cc);
  CameMesh Take() { return {std::move(verts_), std::move(normals_), std::move(faces_)}; }

 private:
  using V3 = CameMesh::V3;
  using Face = CameMesh::Face;
  // Vertex `from` (CameFacet::from) of cell c on the front (back = false) or back.
  size_t Vertex(const CellView& c, const CameCell& cc, int from, bool back);
  size_t Normal(double x, double y, double z) {
    const double l = std::sqrt(x * x + y * y + z * z);
    normals_.push_back({x / l, y / l, z / l});
    return normals_.size() - 1;
  }
  void AddFacet(const CellView& c, const CameCell& cc, const CameFacet& f);
  void AddWall(size_t a0, size_t a1, size_t b0, size_t b1, size_t normal) {
    faces_.push_back({{a0, a1, b1}, {normal, normal, normal}});
    faces_.push_back({{a0, b1, b0}, {normal, normal, normal}});
  }

  const Subdivision& sub_;
  double zr_, zf_, rounding_;
  std::vector<V3> verts_, normals_ = {{0, 0, -1}, {0, 0, 1}};
  std::vector<Face> faces_;
  std::vector<int64_t> ring_slot_;   // subdivision vertex * 2 + back -> mesh vertex
  std::vector<int64_t> cell_slot_;   // this cell's inset vertices (2 per), then the centroid (2)
};

size_t Mesh::Vertex(const CellView& c, const CameCell& cc, int from, bool back) {
  int64_t* slot;
  Vec2 q;
  double z;
  if (from >= 0) {
    const size_t v = static_cast<size_t>(c.vertex_id(from));
    slot = &ring_slot_[2 * v + back];
    q = c.vertex(from), z = zr_;
  } else if (from == kCentroid) {
    slot = &cell_slot_[2 * cc.inset.size() + back];
    q = Centroid(c.polygon()), z = zr_;
  } else {
    const size_t i = static_cast<size_t>(-1 - from);
    slot = &cell_slot_[2 * i + back];
    q = cc.inset[i], z = zf_;
  }
  if (*slot < 0) {
    *slot = static_cast<int64_t>(verts_.size());
    verts_.push_back({q.x, q.y, back ? z : -z});
  }
  return static_cast<size_t>(*slot);
}

// Front and back copies of a facet; ridge vertices first, then flange.
// Rounding: the normal is vertical on the ridge and tilted `rounding` times
// the facet's slope on the flange edge.
void Mesh::AddFacet(const CellView& c, const CameCell& cc, const CameFacet& f) {
  const bool flat = f.ridge >= 3 || !(f.width > 0);
  const double k = flat ? 0 : rounding_ * (zr_ - zf_) / f.width;
  const size_t nf = flat ? 0 : Normal(k * f.inward.x, k * f.inward.y, -1);
  const size_t nb = flat ? 1 : Normal(k * f.inward.x, k * f.inward.y, 1);
  size_t front[3], back[3], nfront[3], nback[3];
  for (size_t q = 0; q < 3; ++q) {
    const bool ridge = static_cast<int>(q) < f.ridge;
    front[q] = Vertex(c, cc, f.from[q], false);
    back[q] = Vertex(c, cc, f.from[q], true);
    nfront[q] = ridge ? 0 : nf;
    nback[q] = ridge ? 1 : nb;
  }
  faces_.push_back({{front[0], front[1], front[2]}, {nfront[0], nfront[1], nfront[2]}});
  faces_.push_back({{back[0], back[2], back[1]}, {nback[0], nback[2], nback[1]}});
}

void Mesh::AddCell(int id, const CameCell& cc) {
  const CellView c = sub_.cell(id);
  cell_slot_.assign(2 * cc.inset.size() + 2, -1);
  for (const CameFacet& f : cc.facets) AddFacet(c, cc, f);
  // Flange walls down to the glass, facing into the opening.
  const int m = static_cast<int>(cc.inset.size());
  for (int q = 0; q < m; ++q) {
    const int q1 = (q + 1) % m;
    const Vec2 nv = detail::InwardNormal(cc.inset[static_cast<size_t>(q)], cc.inset[static_cast<size_t>(q1)]);
    if (nv.x == 0 && nv.y == 0) continue;
    const size_t w = Normal(nv.x, nv.y, 0);
    AddWall(Vertex(c, cc, -1 - q, false), Vertex(c, cc, -1 - q1, false), Vertex(c, cc, -1 - q, true),
            Vertex(c, cc, -1 - q1, true), w);
  }
  // Outline walls: the outside of the border came.
  for (int e = 0; e < c.size(); ++e) {
    if (c.across(e) != kBorder) continue;
    const int e1 = (e + 1) % c.size();
    const Vec2 nv = detail::InwardNormal(c.vertex(e), c.vertex(e1));
    if (nv.x == 0 && nv.y == 0) continue;
    const size_t w = Normal(-nv.x, -nv.y, 0);
    AddWall(Vertex(c, cc, e, false), Vertex(c, cc, e, true), Vertex(c, cc, e1, false), Vertex(c, cc, e1, true), w);
  }
}

}  // namespace

CameMesh BuildCameMesh(const Layout& layout, const CameGeometry& geo, const CameParams& p, size_t first,
                       size_t last) {
  Mesh mesh(layout, p);
  for (size_t id = first; id < last; ++id)
    if (!geo.cells[id].facets.empty()) mesh.AddCell(static_cast<int>(id), geo.cells[id]);
  return mesh.Take();
}

namespace detail {

std::string MeshSdl(const Layout& layout, const CameGeometry& geo, const CameParams& p, const SdlNum& num,
                    size_t first, size_t last) {
  CameMesh m = BuildCameMesh(layout, geo, p, first, last);
  std::string s = "mesh2 {\n";
  const std::pair<const char*, MeshList> lists[] = {{"vertex_vectors", MeshList::Vertices},
                                                    {"normal_vectors", MeshList::Normals},
                                                    {"face_indices", MeshList::Faces},
                                                    {"normal_indices", MeshList::FaceNormals}};
  for (const auto& [block, list] : lists) {
    s += "  " + std::string(block) + " { " + std::to_string(MeshListSize(m, list)) + ",\n";
    AppendMeshList(s, m, list, num);
    s += "  }\n";
  }
  return s;
}

}  // namespace detail

}  // namespace glassgen
