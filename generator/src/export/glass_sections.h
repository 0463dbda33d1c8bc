// The glass stage's sections of NAME.json and NAME.inc.
#pragma once
#include <string>

#include "cells/cells.h"
#include "color/colors.h"
#include "glass/glass.h"
#include "util/json_writer.h"

namespace glassgen {

// NAME.json's "glasses": the glasses the cells use, in code order (each
// cell's "code" names its glass; its "grain" is per cell).
void WriteGlassesJson(const WindowGlass& g, JsonWriter& w);
// NAME_glass.inc: the glasses' tables and each piece's cell, glass,
// colour, grain and outline (the cell inset by half the heart).
std::string GlassDataInc(const std::string& name, const Layout& layout, const CellColors& colors, const WindowGlass& g,
                         double heart);
// NAME.inc's glass section: includes glass_types.inc and NAME_glass.inc;
// the NAME_Glass_Pieces() and NAME_Real() macros.
std::string GlassInc(const std::string& name);

}  // namespace glassgen
