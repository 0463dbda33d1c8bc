// The came of a window: how its pieces are joined and the lead's
// dimensions, parsed once from --joining, --came, --heart, --came-depth,
// --border-came and --came-style (app/options.cpp). Every stage that needs
// the lead reads it from here or from numbers derived from it.
//
// Units: millimetres. With --joining foil (copper foil, the Tiffany
// technique) `face` and `depth` are the solder bead's, and `heart` is the
// border came's alone (the bead has none).
#pragma once
#include <optional>
#include <string>

namespace glassgen {

enum class Joining { Lead, Foil };
std::optional<Joining> ParseJoining(const std::string& s);  // "lead", "foil"
std::string ToString(Joining j);

// How the lead is shown: as geometry in NAME.inc, painted on the image
// layers only, or not at all (the cells still lose nothing to it then).
enum class CameStyle { Geometry, Painted, None };
std::optional<CameStyle> ParseCameStyle(const std::string& s);  // "geometry", "painted", "none"
std::string ToString(CameStyle s);

struct CameSpec {
  Joining joining = Joining::Lead;
  CameStyle style = CameStyle::Geometry;
  double face = 6.35;   // came face width W (0: no lead)
  double heart = 1.6;   // heart: the gap between pieces
  double depth = 6.0;   // overall depth
  double border = 12.7; // border came face width B

  bool Foil() const { return joining == Joining::Foil; }
  // The lead drawn on the window (layers, coverage checks): none with --came-style none.
  bool Shown() const { return style != CameStyle::None && face > 0; }
  // NAME.inc gets the came as geometry.
  bool Geometry() const { return style == CameStyle::Geometry && face > 0; }
};

}  // namespace glassgen
