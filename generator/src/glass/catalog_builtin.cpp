// The built-in generic catalogue (catalog.h): one glass of every type and
// surface, generic names and codes (K cathedral, O opalescent, S streaky,
// W wispy, M mottled, I iridescent), colours chosen for this toolkit, no
// prices, 305 mm (12") square sheets. Not any maker's glasses: a user's
// --catalog file replaces it.
#include "glass/catalog.h"

namespace glassgen {

namespace {

const char* const kBuiltin = R"(code,name,maker,type,surface,color,color2,sheet_mm
K01,clear,generic,cathedral,smooth,#f2f4ef,,305x305
K02,ruby,generic,cathedral,smooth,#9b111e,,305x305
K03,amber,generic,cathedral,smooth,#c47a19,,305x305
K04,gold,generic,cathedral,smooth,#deb23a,,305x305
K05,emerald,generic,cathedral,smooth,#157347,,305x305
K06,cobalt,generic,cathedral,smooth,#1f3f9a,,305x305
K07,violet,generic,cathedral,smooth,#5b2c83,,305x305
K08,sky blue,generic,cathedral,smooth,#6fa8d6,,305x305
K09,rose,generic,cathedral,smooth,#d98aa0,,305x305
K10,olive,generic,cathedral,smooth,#6b7b2a,,305x305
K11,clear hammered,generic,cathedral,hammered,#eef1ea,,305x305
K12,clear seedy,generic,cathedral,seedy,#edf0e8,,305x305
K13,clear rippled,generic,cathedral,rippled,#ebefe9,,305x305
K14,clear granite,generic,cathedral,granite,#e9ece6,,305x305
K15,clear glue-chip,generic,cathedral,glue-chip,#f0f2ee,,305x305
K16,amber seedy,generic,cathedral,seedy,#b86f1c,,305x305
K17,blue rippled,generic,cathedral,rippled,#3b62b0,,305x305
K18,green hammered,generic,cathedral,hammered,#2f8a4e,,305x305
O01,white opal,generic,opalescent,smooth,#f1ede2,,305x305
O02,ivory opal,generic,opalescent,smooth,#e8d9b0,,305x305
O03,sea green opal,generic,opalescent,smooth,#6fa58f,,305x305
O04,sky opal,generic,opalescent,smooth,#8fb3d8,,305x305
O05,red opal,generic,opalescent,smooth,#b23a2e,,305x305
S01,red amber streaky,generic,streaky,smooth,#a8201a,#e39a2b,305x305
S02,blue white streaky,generic,streaky,smooth,#2b4f9e,#dfe7f0,305x305
S03,green amber streaky,generic,streaky,smooth,#2c7a3c,#d9a23a,305x305
W01,amber wispy,generic,wispy,smooth,#c98a2a,#f4efe4,305x305
W02,blue wispy,generic,wispy,smooth,#3f6fb8,#f1f1ee,305x305
M01,amber ring mottle,generic,mottled,smooth,#c78a2e,#7d4713,305x305
M02,green mottle,generic,mottled,smooth,#5d8f3a,#2b4d1c,305x305
I01,clear iridescent,generic,iridescent,smooth,#eef0f0,,305x305
I02,cobalt iridescent,generic,iridescent,smooth,#24479e,,305x305
)";

}  // namespace

Catalog BuiltinCatalog() {
  Catalog c = ParseCatalog(kBuiltin, "built-in catalogue");
  c.source = "built-in";
  return c;
}

}  // namespace glassgen
