// Glass catalogues: the glasses a window may be made of (docs/glass.md).
//
// A glass is a code printed on the pattern, a name, a maker, a type and a
// surface (pov/glass_types.inc renders each), its colour (sRGB; streaky,
// wispy and mottled glass a second one), and optionally a price per m^2
// and its sheet size.
//
// `--catalog FILE` reads a CSV or a JSON file (by its first non-blank
// character: '{' is JSON):
//
//   code,name,maker,type,surface,color,color2,price_m2,sheet_mm
//   GC-R1,ruby,generic,cathedral,smooth,#9b111e,,,305x305
//
//   {"format": "glassgen-catalog", "version": 1, "glasses": [
//     {"code": "GC-R1", "name": "ruby", "maker": "generic", "type": "cathedral",
//      "surface": "smooth", "color": "#9b111e", "sheet_mm": [305, 305]} ]}
//
// CSV: a header naming the columns (any order; code, name, type, color
// required; maker, surface (default smooth), color2, price_m2 or price_ft2,
// sheet_mm (WxH, default 305x305) optional), one glass per line, '#' lines
// and blank lines skipped, fields without quotes or commas. JSON: the same
// keys per glass. Errors name the file and line (JSON: the line where the
// glass's object starts) and throw InputError.
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace glassgen {

enum class GlassType { Cathedral, Opalescent, Streaky, Wispy, Mottled, Iridescent };
enum class GlassSurface { Smooth, Hammered, Seedy, Rippled, Granite, GlueChip };

std::optional<GlassType> ParseGlassType(const std::string& s);
std::optional<GlassSurface> ParseGlassSurface(const std::string& s);
const char* ToString(GlassType t);     // "cathedral", ... (pov/glass_types.inc's names)
const char* ToString(GlassSurface s);  // "smooth", ..., "glue-chip"
// Whether the glass has a direction a cutter keeps (streaks, wisps,
// ripples): its pieces carry a grain arrow and turn only by 180 degrees.
bool HasGrain(GlassType t, GlassSurface s);

struct Glass {
  std::string code;   // 1-16 letters, digits, '-' or '_'
  std::string name;
  std::string maker;  // "generic" for the built-in glasses
  GlassType type = GlassType::Cathedral;
  GlassSurface surface = GlassSurface::Smooth;
  uint32_t srgb = 0;   // 0xRRGGBB
  uint32_t srgb2 = 0xffffff;  // the second colour (streaks, wisps, spots)
  double price_m2 = 0;        // 0: no price given
  double sheet_w = 305, sheet_h = 305;  // mm
};

struct Catalog {
  std::string source;  // "built-in" or the file's path
  std::vector<Glass> glasses;
};

// The small generic catalogue: every type and surface, generic names and
// codes (GC-...), no prices, 305 x 305 mm sheets.
Catalog BuiltinCatalog();
// "builtin" or a file; errors name `flag` or the file.
Catalog LoadCatalog(const std::string& flag, const std::string& name_or_file);
// Parses catalogue text (CSV or JSON); `source` names it in errors.
Catalog ParseCatalog(const std::string& text, const std::string& source);
// The catalogue as CSV in the documented format (reads back the same).
std::string CatalogCsv(const Catalog& catalog);
// Index of the glass nearest to an sRGB colour in CIELAB (Delta E 1976);
// ties go to the first.
int NearestGlass(const Catalog& catalog, uint32_t srgb);
// Index of the glass with this code, or -1.
int FindGlass(const Catalog& catalog, const std::string& code);

}  // namespace glassgen
