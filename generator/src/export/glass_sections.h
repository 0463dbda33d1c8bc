// The glass stage's sections of NAME.json and NAME.inc.
#pragma once
#include <string>

#include "cells/cells.h"
#include "color/colors.h"
#include "glass/glass.h"

namespace glassgen {

// NAME.json's "glasses": the glasses the cells use, in code order (each
// cell's "code" names its glass; its "grain" is per cell).
std::string GlassesJson(const WindowGlass& g);
// NAME_glass.inc: the glasses' tables and each piece's cell, glass,
// colour, grain and outline (the cell inset by half the heart).
std::string GlassDataInc(const std::string& name, const Layout& layout, const CellColors& colors, const WindowGlass& g,
                         double heart);
// NAME.inc's glass section: includes glass_types.inc and NAME_glass.inc;
// the NAME_Glass_Pieces() and NAME_Real() macros.
std::string GlassInc(const std::string& name);
// The identifiers GlassInc declares, for NAME.inc's contents list.
std::string GlassIncIds(const std::string& name);

}  // namespace glassgen
