// The window's files and summary as functions of the stages' results
// (window.h): NAME.json, NAME.inc, the cutting-pattern files.
#include <algorithm>
#include <cstdio>

#include "app/window.h"
#include "layout/layout_json.h"
#include "util/json_writer.h"
#include "util/output_set.h"

namespace glassgen {

void WriteWindowJson(const WindowOptions& o, const WindowResults& r, JsonWriter& w) {
  const std::string& n = o.core.name;
  LayoutJsonExtras extras;
  // Top-level sections in data order: what the window was made from first.
  extras.top_level.push_back({"args", ArgsJson(o.args)});
  if (!o.overrides.empty()) extras.top_level.push_back({"overrides", OverridesJson(o.overrides)});
  if (!r.under_came.empty())
    extras.top_level.push_back({"covered_by_came", "[" + IdList(r.under_came, r.under_came.size()) + "]"});
  if (o.Wants("png")) extras.top_level.push_back({"images", ImagesJson(n, *r.image_size)});
  extras.top_level.push_back({"came", CameJson(o.came, r.came ? &*r.came : nullptr)});
  if (r.pattern) {
    extras.top_level.push_back({"bom", BomToJson(r.pattern->bom)});
    extras.top_level.push_back({"cuttability", CuttabilityJson(*r.pattern, o.pattern)});
  }
  // Per cell after the layout's own fields: colours, then the piece.
  const CellColors& c = r.colors;
  const Pattern* pattern = r.pattern ? &*r.pattern : nullptr;
  extras.per_cell = [&c, pattern](int id, JsonWriter& w) {
    const size_t k = static_cast<size_t>(id);
    w.Key("value").Number(c.values[k]).Key("color").String(HexColor(c.colors[k]));
    w.Key("code").String(c.codes[k]).Key("density").Number(c.densities[k]);
    if (pattern) WritePieceFields(*pattern, id, w);
  };
  WriteLayoutJson(r.layout, extras, w);
}

std::vector<IncSection> WindowIncSections(const WindowOptions& o, const WindowResults& r) {
  const std::string& n = o.core.name;
  const std::string object = r.came ? CameObjectSdl(r.layout, *r.came, o.came.params, o.came.repr, n) : "";
  const bool data = !object.empty();
  const bool pieces = data && std::any_of(r.came->cells.begin(), r.came->cells.end(),
                                          [](const CameCell& c) { return c.inset.size() >= 3; });
  std::string data_ids;
  if (data)
    data_ids = ", from " + n + "_came.inc: " + n + "_Came_Vertices, " + n + "_Came_Normals, " + n + "_Came_Faces, " +
               n + "_Came_Face_Normals" + (pieces ? ", " + n + "_Glass_Vertices, " + n + "_Glass_Faces" : std::string());
  const std::string layer_ids = n + "_Px_Per_Mm, " + n + "_Finish, " + n + "_Lead_Finish, " + n + "_Lead_Color, " + n +
                                "_Clear_Color, " + (o.Wants("png") ? n + "_Color_Pigment, " + n + "_Glass_Pigment, " : "") +
                                n + "_Pigment, " + n + "_Texture";
  return {
      {layer_ids, TextureInc(n, *r.image_size, o.Wants("png"), o.core.joining == "foil")},
      {n + "_Came_Depth, " + n + "_Has_Came, " + n + "_Came_Texture, " + n + "_Came" + data_ids, CameInc(n, o.came, object)},
      {n + "_Outline, " + n + "_Outline_Points, " + n + "_Glass, " + n + ", " + n + "_On_Surface(Surf)",
       WindowInc(r.layout, n, data, pieces)},
  };
}

void WriteWindowFiles(const WindowOptions& o, WindowResults& r, OutputSet& files) {
  const std::string& n = o.core.name;
  if (r.pattern)
    r.pages = WritePatternFiles(r.layout, *r.pattern, o.pattern, {o.Wants("svg"), o.Wants("dxf"), o.Wants("bom"), o.Wants("pdf")}, n,
                                files);
  if (o.Wants("inc")) {
    files.WriteFile(n + ".inc", IncludeFile(n, o.core.command_line, r.layout, WindowIncSections(o, r)));
    if (r.came && r.came->facet_count > 0)
      files.WriteFile(n + "_came.inc", CameDataInc(r.layout, *r.came, o.came.params, n));
  }
  if (o.Wants("json"))
    files.WriteFileWith(n + ".json", [&](std::ostream& out) {
      JsonWriter w(&out);
      WriteWindowJson(o, r, w);
    });
}

std::vector<std::string> WindowSummary(const WindowOptions& o, const WindowResults& r) {
  std::vector<std::string> s;
  if (r.photo_run) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "photo sites (%.3f s placed, %.3f s nudged), %u pieces flagged for cutting",
                  r.photo_run->place_seconds, r.photo_run->nudge_seconds, r.photo_run->flags_left);
    s.push_back(buf);
  }
  if (r.nudge) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "--fix-small nudge moved %zu sites (largest %.1f mm, mean %.1f mm; %zu pieces still flagged)",
                  r.nudge->moved, r.nudge->max_mm, r.nudge->mean_mm, r.nudge->nudge.flagged_left);
    s.push_back(buf);
  }
  if (o.Wants("png")) s.push_back("png " + std::to_string(r.image_size->width) + "x" + std::to_string(r.image_size->height));
  if (r.came) s.push_back("came " + ToString(o.came.repr) + " " + std::to_string(r.came->facet_count) + " facets");
  if (r.pattern)
    for (auto& line : PatternSummary(*r.pattern, o.pattern, r.pages)) s.push_back(std::move(line));
  return s;
}

}  // namespace glassgen
