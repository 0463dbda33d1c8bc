// NAME.json, the layout file ("glassgen-layout", version 1): millimetres,
// origin at the lower-left of the outline's bounding box, y up, polygons
// counter-clockwise without a repeated closing vertex (docs/formats.md).
//
// One writer: WriteLayoutJson writes the whole file through one JsonWriter,
// so every number is in the shortest form that reads back to the same
// double. A stage adds to it as data: a JsonSection (a top-level member:
// its key and a function writing its value into the writer) and fields per
// cell; app/window_writers.cpp lists them in file order.
#pragma once
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "cells/cells.h"
#include "util/json_writer.h"

namespace glassgen {

// A top-level member of NAME.json: `"key": value`, the value written by
// `write` (one JSON value, with the writer's Number, Int, String, ...).
struct JsonSection {
  std::string key;
  std::function<void(JsonWriter&)> write;
};

struct LayoutJsonExtras {
  // Called inside each cell object after the core fields; write
  // `, "key": value` pairs with JsonWriter::Key(...).
  std::function<void(int id, JsonWriter&)> per_cell;
  // Top-level members after the lattice, in this order.
  std::vector<JsonSection> top_level;
};

std::string LayoutToJson(const Layout& layout, const LayoutJsonExtras& extras = {});
// The same text into `w` (a writer with a sink streams it).
void WriteLayoutJson(const Layout& layout, const LayoutJsonExtras& extras, JsonWriter& w);

// Reads a layout file. Throws InputError naming the file on malformed input.
Layout ReadLayoutJson(const std::string& path);
// The same from the file's text; `source` names it in errors.
Layout ParseLayoutJson(const std::string& text, const std::string& source);

}  // namespace glassgen
