// NAME.inc, the POV-Ray include, written by IncludeFile alone, with
// POV-Ray's include-file conventions: a header with the full command line
// (no timestamp, so output is byte-reproducible), a contents list and a
// version guard around the sections, which are written in the order given.
//
// A stage adds to NAME.inc by handing over an IncSection: the SDL of its
// declarations, and the data file NAME.inc includes for it, if any
// (NAME_came.inc). The header is derived from what the sections declare:
// the Contents list names every `#declare X` and `#macro X(...)` of each
// section and of its data file, in order, and the list of what a scene may
// declare first names every `#ifndef(X) #declare X`. A new declaration is
// listed without its name being typed twice.
#pragma once
#include <string>
#include <vector>

#include "cells/cells.h"

namespace glassgen {

struct IncSection {
  std::string text;       // SDL: declarations, at the top level of NAME.inc
  std::string data_file;  // the data file the section includes ("" for none) ...
  std::string data_text;  // ... and its SDL, whose declarations the Contents list names too
};

std::string IncludeFile(const std::string& name, const std::string& command_line, const Layout& layout,
                        const std::vector<IncSection>& sections);

// The identifiers `sdl` declares at any depth, in order, each once:
// `#declare X` gives "X", `#macro X(A, B)` gives "X(A, B)"; `#local` none.
std::vector<std::string> DeclaredIds(const std::string& sdl);
// Those declared as `#ifndef(X) #declare X`: a scene's own X comes first.
std::vector<std::string> OverridableIds(const std::string& sdl);

}  // namespace glassgen
