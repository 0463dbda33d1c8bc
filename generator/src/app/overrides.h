// Per-piece glass overrides and design files.
//
// `--override N=GLASS` (repeatable) gives piece N (the number on the
// pattern) another glass: a code of the run's --palette, or a colour
// #rrggbb. Every output honours it: the override is applied to the cells'
// colours before any writer runs, so NAME.inc's maps, NAME.svg, NAME.dxf,
// the PDF and the BOM all see one colour stage. NAME.json records the
// overrides ("overrides": [{"piece": N, "glass": "R2"}, ...]) next to the
// window's own arguments ("args"), and `glassgen window --design NAME.json`
// runs those arguments and overrides again (flags given after it win).
#pragma once
#include <string>
#include <vector>

#include "cells/cells.h"
#include "color/colors.h"

namespace glassgen {

struct WindowOptions;

struct GlassOverride {
  int piece = 0;      // pattern number, 1..N
  std::string glass;  // palette code or "#rrggbb"
};

// "N=GLASS" per --override value; throws InputError naming --override.
std::vector<GlassOverride> ParseOverrides(const std::vector<std::string>& values);

// Recolours every cell of each overridden piece (numbered as the pattern
// numbers them). Throws InputError naming --override for a piece the
// window does not have or a glass the palette does not have.
void ApplyOverrides(const WindowOptions& o, const Layout& layout, CellColors& colors);

class JsonWriter;

// NAME.json's "overrides" value.
void WriteOverridesJson(const std::vector<GlassOverride>& overrides, JsonWriter& w);

// The arguments NAME.json records ("args"): the window's own, without the
// ones that cannot change it (--out, --formats, --threads, -q, -v) and with
// --photo by its file name, so the record does not depend on where it ran.
std::vector<std::string> DesignArgs(const std::vector<std::string>& args);
void WriteArgsJson(const std::vector<std::string>& args, JsonWriter& w);

// `glassgen window --design FILE ...`: FILE's "args" and "overrides" (as
// --override flags) before the other arguments, less any flag those repeat;
// --photo's file name is looked for next to FILE. Other arguments are
// returned unchanged. Throws InputError naming --design.
std::vector<std::string> ExpandDesign(const std::vector<std::string>& args);

}  // namespace glassgen
