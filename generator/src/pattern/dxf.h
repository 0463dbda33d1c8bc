// NAME.dxf: the cut layer for waterjets and plotters.
//
// Contract: AutoCAD R14 text DXF (AC1014), $INSUNITS 4 (millimetres), y up as
// in the layout (no flip). One closed LWPOLYLINE (flag 70 = 1) per piece on
// layer CUT (colour 1, red), vertices counter-clockwise in shortest
// round-trip form (reads back to the same doubles), in numbering order; each
// piece's number as TEXT at its centre on layer NUMBERS (never cut).
#pragma once
#include <string>

#include "pattern/pieces.h"

namespace glassgen {

std::string PatternDxf(const PieceSet& set);

}  // namespace glassgen
