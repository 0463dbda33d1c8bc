// The window's files and summary as functions of the stages' results
// (window.h): NAME.json, NAME.inc, the cutting-pattern files.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "app/window.h"
#include "export/glass_sections.h"
#include "layout_json/layout_json.h"
#include "util/json_writer.h"
#include "util/output_set.h"

namespace glassgen {

void WriteWindowJson(const WindowOptions& o, const WindowResults& r, JsonWriter& w) {
  const std::string& n = o.core.name;
  LayoutJsonExtras extras;
  // Top-level sections in file order: what the window was made from first.
  extras.top_level.push_back({"args", [&o](JsonWriter& w) { WriteArgsJson(o.args, w); }});
  if (!o.overrides.empty())
    extras.top_level.push_back({"overrides", [&o](JsonWriter& w) { WriteOverridesJson(o.overrides, w); }});
  if (!r.under_came.empty())
    extras.top_level.push_back({"covered_by_came", [&r](JsonWriter& w) {
                                  w.Raw("[");
                                  for (size_t k = 0; k < r.under_came.size(); ++k) {
                                    if (k) w.Raw(", ");
                                    w.Int(r.under_came[k]);
                                  }
                                  w.Raw("]");
                                }});
  if (r.curves)
    extras.top_level.push_back({"lines", [&](JsonWriter& w) {
                                  w.Raw("{").Key("kind", false).String("curved").Key("curve").Number(o.core.curve);
                                  w.Key("curves").Int(r.curves->curves).Key("eased_vertices").Int(r.curves->eased);
                                  w.Key("fix_rounds").Int(r.curves->fix_rounds).Raw("}");
                                }});
  if (o.Wants("png"))
    extras.top_level.push_back({"images", [&](JsonWriter& w) { WriteImagesJson(n, *r.image_size, w); }});
  extras.top_level.push_back({"came", [&](JsonWriter& w) { WriteCameJson(o.came, r.came ? &*r.came : nullptr, w); }});
  extras.top_level.push_back({"glasses", [&r](JsonWriter& w) { WriteGlassesJson(r.glass, w); }});
  if (r.pattern) {
    extras.top_level.push_back({"bom", [&r](JsonWriter& w) { WriteBomJson(r.pattern->bom, w); }});
    extras.top_level.push_back({"cuttability", [&](JsonWriter& w) { WriteCuttabilityJson(*r.pattern, o.pattern, w); }});
  }
  // Per cell after the layout's own fields: colours, then the piece.
  const CellColors& c = r.colors;
  const Pattern* pattern = r.pattern ? &*r.pattern : nullptr;
  const WindowGlass& glass = r.glass;
  extras.per_cell = [&c, &glass, pattern](int id, JsonWriter& w) {
    const size_t k = static_cast<size_t>(id);
    w.Key("value").Number(c.values[k]).Key("color").String(HexColor(c.colors[k]));
    w.Key("code").String(c.codes[k]).Key("density").Number(c.densities[k]);
    w.Key("grain").Number(std::round(glass.grain[k] * 100) / 100);
    if (pattern) WritePieceFields(*pattern, id, w);
  };
  WriteLayoutJson(r.layout, extras, w);
}

std::vector<IncSection> WindowIncSections(const WindowOptions& o, const WindowResults& r) {
  const std::string& n = o.core.name;
  const bool data = r.came && r.came->facet_count > 0;  // came geometry: NAME_came.inc holds it
  const Layout& came_layout = r.came_layout ? *r.came_layout : r.layout;  // curved: the came's sampled cells
  const std::string object = data ? CameObjectSdl(came_layout, *r.came, o.came.params, o.came.repr, n) : "";
  const bool pieces = data && std::any_of(r.came->cells.begin(), r.came->cells.end(),
                                          [](const CameCell& c) { return c.inset.size() >= 3; });
  IncSection came{CameInc(n, o.came, object), "", ""};
  if (data) came.data_file = n + "_came.inc", came.data_text = CameDataInc(came_layout, *r.came, o.came.params, n);
  return {
      {TextureInc(n, *r.image_size, o.Wants("png"), o.core.came.Foil()), "", ""},
      std::move(came),
      {WindowInc(r.layout, n, data, pieces), "", ""},
      {GlassInc(n), n + "_glass.inc", GlassDataInc(n, r.layout, r.colors, r.glass, o.core.came.heart)},
  };
}

void WriteWindowFiles(const WindowOptions& o, WindowResults& r, OutputSet& files) {
  const std::string& n = o.core.name;
  if (r.pattern)
    r.pages = WritePatternFiles(r.layout, *r.pattern, o.pattern, {o.Wants("svg"), o.Wants("dxf"), o.Wants("bom"), o.Wants("pdf")}, n,
                                files);
  if (o.Wants("inc")) {
    const std::vector<IncSection> sections = WindowIncSections(o, r);
    files.WriteFile(n + ".inc", IncludeFile(n, o.core.command_line, r.layout, sections));
    for (const IncSection& sec : sections)
      if (!sec.data_file.empty()) files.WriteFile(sec.data_file, sec.data_text);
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
  if (r.curves)
    s.push_back("curved lines: " + std::to_string(r.curves->curves) + " curves (" + std::to_string(r.curves->eased) +
                " vertices eased)");
  if (o.Wants("png")) s.push_back("png " + std::to_string(r.image_size->width) + "x" + std::to_string(r.image_size->height));
  if (r.came) s.push_back("came " + ToString(o.came.repr) + " " + std::to_string(r.came->facet_count) + " facets");
  if (r.pattern)
    for (auto& line : PatternSummary(*r.pattern, o.pattern, r.pages)) s.push_back(std::move(line));
  return s;
}

}  // namespace glassgen
