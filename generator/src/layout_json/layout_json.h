// NAME.json, the layout file ("glassgen-layout", version 1): millimetres,
// origin at the lower-left of the outline's bounding box, y up, polygons
// counter-clockwise without a repeated closing vertex. The window's writer
// (app/window_json.cpp) adds the stages' per-cell fields and top-level
// sections through LayoutJsonExtras.
#pragma once
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "cells/cells.h"
#include "util/json_writer.h"

namespace glassgen {

struct LayoutJsonExtras {
  // Called inside each cell object after the core fields; write
  // `, "key": value` pairs with JsonWriter::Key(...).
  std::function<void(int id, JsonWriter&)> per_cell;
  // Extra top-level members: key and raw JSON text of the value.
  std::vector<std::pair<std::string, std::string>> top_level;
};

std::string LayoutToJson(const Layout& layout, const LayoutJsonExtras& extras = {});
// The same text into `w` (a writer with a sink streams it).
void WriteLayoutJson(const Layout& layout, const LayoutJsonExtras& extras, JsonWriter& w);

// Reads a layout file. Throws InputError naming the file on malformed input.
Layout ReadLayoutJson(const std::string& path);
// The same from the file's text; `source` names it in errors.
Layout ParseLayoutJson(const std::string& text, const std::string& source);

}  // namespace glassgen
