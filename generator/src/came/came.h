// Lead came as geometry, and the window object of NAME.inc (glass and came).
//
// Contract: the came face of each cell is the ring between its polygon and
// the polygon inset by W/2 on edges shared with a neighbour (W = --came) and
// by B on edges on the window outline (B = max(--border-came, W/2)). The rings of all
// cells and the inset pieces tile the window exactly (both are cut from the
// cells along the same lines), so joints are clean at every vertex - three-
// way, four-way, at the border - with no gaps, overlaps or spikes.
//
// The border came is a band of width B along the whole outline, so it also
// trims cells that come within B of the outline without touching it (the
// same lead the image layers paint).
//
// Each ring is triangulated between the cell polygon (the came's ridge,
// z = -depth/2 in front, +depth/2 behind) and the inset (the flange edge,
// lower by kFlangeDrop of the half depth), which bevels the face; mesh2
// normals round it. Cells too small for any glass are all lead, flat.
//
// Units: millimetres, window in the x-y plane, lower-left at the origin,
// glass (a single surface) at z = 0 facing -z; polygons counter-clockwise.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "came/came_spec.h"
#include "cells/cells.h"
#include "geom/geometry.h"
#include "util/json_writer.h"

namespace glassgen {

// How NAME_Came is written to NAME.inc (hidden option --came-repr).
enum class CameRepr {
  Mesh2,  // one mesh2 of bevelled facets with rounding normals (default: see came_repr.sh)
  Meshes, // the same, one mesh2 per cell
  Prism,  // one flat-faced prism per cell (outer polygon minus inset)
  Box     // one box per edge, extended at joints (baseline; overlaps and spikes)
};
std::optional<CameRepr> ParseCameRepr(const std::string& s);
std::string ToString(CameRepr r);

struct CameParams {
  double face = 6.35;     // H-came face width W, mm
  double border = 12.7;   // border came face width B, mm
  double depth = 6.0;     // overall depth, mm (front ridge at -depth/2, back at +depth/2)
  // Normal tilt at the flange edge, in multiples of the facet's slope: 2
  // rounds a lead came's face a little; a solder bead is nearly half-round.
  double rounding = 2;
};

// The solder bead of copper-foil work (--joining foil), from the usual craft
// figures: 7/32" foil on 1/8" (3 mm) glass laps ~1.2 mm onto each face of
// each piece, so the bead over a joint is 2 x 1.2 mm + the 0.8 mm gap, about
// 1/8" (3.2 mm) wide; a good bead stands ~1.2 mm proud of the glass, so
// its ridge is 1.5 + 1.2 = 2.7 mm from the glass's mid-plane on each face
// (depth 5.4 mm). Its face drops by kFlangeDrop of that to 1.49 mm: the
// glass surface. A half-round profile of that width and height meets the
// glass at ~74 degrees from the vertical: rounding 4 tilts the edge normal
// by 72 (lead's 2 would give 57).
constexpr double kSolderBeadWidth = 3.2;
constexpr double kSolderBeadDepth = 5.4;
constexpr double kSolderBeadRounding = 4;

// The stage's options. The geometry is built only for NAME.inc, when
// spec.Geometry() (--came-style geometry and a face wider than 0).
struct CameOptions {
  CameSpec spec;                    // the came as given
  CameParams params;                // its geometry (a solder bead's rounding with foil)
  CameRepr repr = CameRepr::Mesh2;  // --came-repr
};

// Fraction of the half depth by which the face drops from ridge to flange edge.
constexpr double kFlangeDrop = 0.45;

// One planar facet (a triangle) of a cell's came face.
struct CameFacet {
  Polygon poly;     // CCW; the first `ridge` vertices are at ridge height, the rest on the flange edge
  int ridge = 2;    // 2: on a cell edge, 1: facing an inset edge, 3: a flat all-lead fan
  Vec2 inward;      // unit normal of the edge the facet slopes from, pointing toward the glass
  double width = 0; // ridge-to-flange distance across the facet, mm
  int edge = -1;    // cell edge index the facet stands on, or -1
  // Where each vertex of `poly` comes from, so meshes share vertices by id:
  // k >= 0 the cell's ring vertex k (shared with the neighbours), -1 - q the
  // inset vertex q, kCentroid the cell's centroid (flat fan).
  int from[3] = {0, 0, 0};
};
constexpr int kCentroid = -1000000;

struct CameCell {
  Polygon inset;                   // the visible glass (empty when the cell is all lead)
  std::vector<CameFacet> facets;   // tile polygon minus inset
};

struct CameGeometry {
  std::vector<CameCell> cells;  // by cell id
  double lead_area = 0;         // sum of facet areas, mm^2
  double glass_area = 0;        // sum of inset areas, mm^2
  size_t facet_count = 0;
};

// The came face of every cell. Deterministic, single-threaded.
// `insets` (--lines curved, curves/lead_curves.h SampleCurves): each cell's
// glass given, the exact inset of its arcs, instead of the polygon's inset.
CameGeometry BuildCame(const Layout& layout, const CameParams& params, const std::vector<Polygon>* insets = nullptr);

// The NAME_Came object (POV-Ray SDL, no trailing newline issues), for tests
// and for the stage. `name` prefixes identifiers.
std::string CameObjectSdl(const Layout& layout, const CameGeometry& geo, const CameParams& params,
                          CameRepr repr, const std::string& name);

// NAME.json's "came" value; `geo` is null when no geometry was built.
void WriteCameJson(const CameOptions& options, const CameGeometry* geo, JsonWriter& w);
// The NAME.inc section declaring NAME_Came_Depth, NAME_Has_Came,
// NAME_Came_Texture and NAME_Came; `object` is CameObjectSdl's text, or ""
// for an invisible placeholder (no geometry).
std::string CameInc(const std::string& name, const CameOptions& options, const std::string& object);
// The NAME.inc section declaring NAME_Outline, NAME_Outline_Points,
// NAME_Glass, NAME (the glass polygon and the came in one union) and the
// macro NAME_On_Surface(Surf); `came_data`: NAME_came.inc holds the came
// (else the lead is painted), `glass_pieces`: and glass pieces.
std::string WindowInc(const Layout& layout, const std::string& name, bool came_data, bool glass_pieces);

// The came as one triangle mesh (what NAME_came.inc holds): vertices in mm
// (x, y in the window, z the height: the front ridge at -depth/2), unit
// normals, and per triangle its vertex and normal indices. Ring vertices
// are named by their subdivision vertex id, so neighbouring cells share them
// and the mesh is watertight at every joint.
struct CameMesh {
  struct V3 { double x, y, z; };
  struct Face { size_t v[3], n[3]; };
  std::vector<V3> vertices, normals;
  std::vector<Face> faces;
};
// The mesh of the facets of cells [first, last).
CameMesh BuildCameMesh(const Layout& layout, const CameGeometry& geo, const CameParams& params, size_t first,
                       size_t last);

// NAME_came.inc: the came mesh and the glass pieces (each cell's visible
// glass, a fan of triangles) as SDL arrays, from which NAME.inc builds
// NAME_Came and NAME_On_Surface maps the window onto curved surfaces.
std::string CameDataInc(const Layout& layout, const CameGeometry& geo, const CameParams& params,
                        const std::string& name);

namespace detail {
// Fixed-point numbers for SDL with a resolution tied to the window's cells
// (1e-6 of a cell), trailing zeros trimmed.
struct SdlNum {
  int decimals;
  explicit SdlNum(const Layout& layout);
  void Put(std::string& s, double v) const;
  void Vec(std::string& s, double x, double y, double z) const;
  void Uv(std::string& s, Vec2 p) const;
};

// Appends one of the mesh's lists as SDL items, one per line, comma-separated.
enum class MeshList { Vertices, Normals, Faces, FaceNormals };
size_t MeshListSize(const CameMesh& m, MeshList list);
void AppendMeshList(std::string& s, const CameMesh& m, MeshList list, const SdlNum& num);

// One mesh2 of the facets of cells [first, last), without its closing brace
// (--came-repr meshes).
std::string MeshSdl(const Layout& layout, const CameGeometry& geo, const CameParams& p, const SdlNum& num,
                    size_t first, size_t last);

// Unit normal of segment a-b pointing to its left (into a CCW polygon), 0 if a == b.
Vec2 InwardNormal(Vec2 a, Vec2 b);

// Polygon inset by a distance per edge (convex CCW in/out); labels[k] of the
// result is the input edge whose moved line produced result edge k.
LabeledPolygon InsetPerEdge(const Polygon& poly, const std::vector<double>& dist);
}  // namespace detail

}  // namespace glassgen
