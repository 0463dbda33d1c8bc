// The print PDF (pdf.h): what the PDF library needs of pattern code, then
// the library's drawing.
#include "export/pdf.h"

#include "util/error.h"
#include "util/plugin.h"

namespace glassgen {
namespace {

constexpr const char* kLibName = "libglassgen_pdf.so";

const Plugin<detail::PdfApi>& Library() {
  static const Plugin<detail::PdfApi> lib(kLibName, "GLASSGEN_PDF_LIB", "glassgen_pdf_api", detail::kPdfApiVersion);
  return lib;
}

}  // namespace

std::string PatternPdf(const PatternDoc& d, const PrintPlan& plan, const std::string& name) {
  const auto& lib = Library();
  if (!lib.api)
    throw OutputError(name + ": cannot write the PDF: PDF support (" + kLibName + ") not found: " + lib.error);
  detail::PdfInput in;
  in.doc = &d, in.plan = &plan;
  for (size_t pi = 0; pi < d.set->pieces.size(); ++pi) {
    const PieceCut& c = d.report->pieces[pi];
    in.label_at.push_back(LabelPoint(d.set->pieces[pi]));
    in.label_size.push_back(LabelSize(c));
    in.flag_names.push_back(CutFlagNames(c.flags & ~static_cast<unsigned>(kCutShortEdge)));
  }
  std::string bytes, error;
  if (!lib.api->render(in, &bytes, &error)) throw OutputError(name + ": " + error);
  return bytes;
}

}  // namespace glassgen
