// Glass palettes: how a cell's value in [0, 1) becomes an sRGB colour, a
// pigment density and a glass code for the cutting pattern.
//
// Palette file format ("glassgen-palette 1", text, one item per line, '#'
// starts a comment, blank lines ignored):
//
//   glassgen-palette 1
//   mode bands          # bands | smooth | discrete (default bands)
//   vary 0.3            # bands only: shade range within an entry, 0..1 (default 0.3)
//   R1 #9b111e 1.0 ruby # CODE #rrggbb [DENSITY] [name...]
//
// CODE is 1-8 letters/digits (the glass code printed on patterns), the colour
// is sRGB, DENSITY in [0, 1] is how much pigment the glass holds (1 = fully
// coloured, 0 = clear glass; default 1). With N entries the value picks:
//   discrete  entry floor(v N), its exact colour;
//   bands     entry floor(v N), shaded by the rest of v (t = v N - k): the
//             colour is scaled in linear light by 1 + vary (0.5 - t), light to
//             dark, the way one colour of cathedral glass varies sheet to sheet;
//   smooth    interpolation in linear light between consecutive entries
//             (v N - 0.5 between entry centres, clamped at the ends).
// Every mode reports the entry (band) index floor(v N), which
// --distinct-neighbors keeps different between neighbouring cells.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace glassgen {

enum class PaletteMode { Bands, Smooth, Discrete };

struct PaletteEntry {
  std::string code;   // e.g. "R1"
  uint32_t srgb = 0;  // 0xRRGGBB
  double density = 1; // 1: full pigment, 0: clear glass
  std::string name;
};

struct Palette {
  std::string name;
  PaletteMode mode = PaletteMode::Bands;
  double vary = 0.3;
  std::vector<PaletteEntry> entries;
};

struct PaletteColor {
  uint32_t srgb = 0;
  double density = 1;
  int entry = 0;  // band index floor(v N)
};

// The named palettes (medieval, cathedral, pastel, spectrum, grey).
std::vector<std::string> PaletteNames();
// A named palette or, when `name_or_file` is not a name, a palette file.
// Throws InputError naming `flag` (or the file) on an unknown name or a
// malformed file.
Palette LoadPalette(const std::string& flag, const std::string& name_or_file);
// Parses palette text; `source` names it in errors.
Palette ParsePalette(const std::string& text, const std::string& source);
// The colour for value v in [0, 1).
PaletteColor PaletteLookup(const Palette& p, double v);
// Index of the entry nearest to an sRGB colour (in linear RGB).
int NearestEntry(const Palette& p, uint32_t srgb);

// sRGB <-> linear light, per channel in [0, 1].
double SrgbToLinear(double c);
double LinearToSrgb(double c);
uint32_t PackSrgb(double r_lin, double g_lin, double b_lin);  // linear in, sRGB 8-bit packed out
void UnpackLinear(uint32_t srgb, double rgb_lin[3]);
std::string HexColor(uint32_t srgb);  // "#rrggbb"

}  // namespace glassgen
