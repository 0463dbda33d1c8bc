// NAME.inc: the POV-Ray include, with POV-Ray's include-file conventions:
// a header with the full command line (no timestamp, so output is
// byte-reproducible), a contents list and a version guard around the
// sections, which are written in the order given.
#pragma once
#include <string>
#include <vector>

#include "cells/cells.h"

namespace glassgen {

struct IncSection {
  std::string title;  // the identifiers it declares, for the contents list
  std::string text;
};

std::string IncludeFile(const std::string& name, const std::string& command_line, const Layout& layout,
                        const std::vector<IncSection>& sections);

}  // namespace glassgen
