// NAME_pattern.pdf: a print plan (print_plan.h) drawn as vector PDF through
// cairo's PDF surface, one PDF page per plan page, 1 mm = 72/25.4 pt.
//
// Content area of tile and 1:1 pages, clipped to the plan's rectangle:
// the cartoon (lead at heart width, black, the border heart line and the
// outer edge), the cut templates (pure red rgb(255,0,0) 0.025 mm hairlines),
// piece numbers and codes, the cuttability warnings and the registration
// marks; then the page furniture (test square, page map, legend, page text).
// Deterministic: no timestamps (the creation date is fixed), so the bytes
// depend on the inputs only.
#pragma once
#include <string>

#include "pattern/print_plan.h"

namespace glassgen {

// The PDF's bytes; throws OutputError naming `name` when cairo fails.
std::string PatternPdf(const PatternDoc& doc, const PrintPlan& plan, const std::string& name);

}  // namespace glassgen
