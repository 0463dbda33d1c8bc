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
//
// The drawing is in libglassgen_pdf.so (export/cairo/), opened on the
// first PDF like the image library (util/plugin.h; $GLASSGEN_PDF_LIB, else
// next to the binary): cairo and the 17 libraries it needs load only then.
#pragma once
#include <string>
#include <vector>

#include "export/print_plan.h"

namespace glassgen {

// The PDF's bytes; throws OutputError naming `name` when cairo fails or the
// PDF library is missing.
std::string PatternPdf(const PatternDoc& doc, const PrintPlan& plan, const std::string& name);

namespace detail {
// What the PDF library draws: the document and plan, with per piece the
// label point and size and the warning text computed here (pattern code the
// library does not link).
struct PdfInput {
  const PatternDoc* doc = nullptr;
  const PrintPlan* plan = nullptr;
  std::vector<Vec2> label_at;
  std::vector<double> label_size;
  std::vector<std::string> flag_names;  // CutFlagNames without short-edge
};
// The table libglassgen_pdf.so exports as glassgen_pdf_api (same compiler,
// same libstdc++: C++ types cross the boundary; nothing is thrown across it).
struct PdfApi {
  int version;
  bool (*render)(const PdfInput&, std::string* bytes, std::string* error);
};
constexpr int kPdfApiVersion = 1;
}  // namespace detail

}  // namespace glassgen
