// NAME.dxf: the cut templates for waterjets, plotters, CAD and CAM.
//
// Contract: millimetres, y up as in the layout (no flip). One closed
// polyline per piece with glass (--lines curved: its arcs as vertex bulges,
// group 42: the template's own arcs, exact), vertices counter-clockwise in shortest
// round-trip form (they read back to the same doubles), in numbering order,
// on layer CUT (colour 1, red) or, with layers = Glass, on CUT_<code> per
// glass code; each piece's number as TEXT at its label point on layer
// NUMBERS (colour 7, never cut).
//   R2000 (AC1015, the default): the full structure a strict reader wants
//     (ezdxf's "minimal DXF content" for R13+): HEADER with $ACADVER,
//     $HANDSEED, $INSUNITS 4 (mm); empty CLASSES; TABLES with the default
//     entries (VPORT *ACTIVE, LTYPE ByBlock/ByLayer/Continuous, LAYER 0,
//     STYLE and DIMSTYLE Standard, APPID ACAD, BLOCK_RECORD model and paper
//     space); BLOCKS of both spaces; ENTITIES with handles, owners and
//     subclass markers (LWPOLYLINE, TEXT); OBJECTS with the root dictionary
//     and ACAD_GROUP.
//   R12 (AC1009): for old laser and router software; no handles, POLYLINE /
//     VERTEX / SEQEND; R12 has no units variable, so millimetres are stated
//     in a 999 comment only.
// Hand-written rather than with dxflib 3.26 (Debian libdxflib-dev): its
// R2000 objects carry owner handles ezdxf's audit has to fix (13 fixes), its
// coordinates do not read back to the same doubles, and its writer puts
// BLOCK_RECORD and OBJECTS into R12 files. These files audit with 0 errors
// and 0 fixes (tests/dxf_test.cpp, ezdxf 0.18 and 1.4).
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "design/pieces.h"

namespace glassgen {

enum class DxfVersion { R2000, R12 };
std::optional<DxfVersion> ParseDxfVersion(const std::string& s);  // "2000", "r12"
enum class DxfLayers { Cut, Glass };
std::optional<DxfLayers> ParseDxfLayers(const std::string& s);    // "cut", "glass"

struct DxfOptions {
  DxfVersion version = DxfVersion::R2000;
  DxfLayers layers = DxfLayers::Cut;
  std::vector<std::string> codes;  // glass code per piece (PieceSet order); needed for Glass
  std::string title;               // the 999 comment line
};

std::string PatternDxf(const PieceSet& set, const DxfOptions& options = {});

// Layer of piece pi: "CUT", or "CUT_<code>" with characters DXF forbids in
// names replaced by '_'.
std::string DxfCutLayer(const DxfOptions& options, size_t piece);

}  // namespace glassgen
