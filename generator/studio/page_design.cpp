// The page's design to window arguments and back (design.h).
#include "page_design.h"

#include <algorithm>
#include <set>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "color/palette.h"
#include "util/format.h"

namespace glassgen::studio {
namespace {

using nlohmann::json;

// The flags a design may set, all of them values (no file names).
const std::set<std::string>& ValueFlags() {
  static const std::set<std::string> flags = {
      "name", "outline", "size", "cell", "jitter", "seed", "joining", "came", "heart", "came-depth", "border-came",
      "came-style", "colors", "palette", "color-seed", "glasses", "glass-amount", "sites", "pieces", "fit", "focus",
      "min-piece", "min-width", "min-angle", "min-edge", "fix-small", "print"};
  return flags;
}
const std::set<std::string>& SwitchFlags() {
  static const std::set<std::string> flags = {"distinct-neighbors"};
  return flags;
}

std::string Text(const std::string& key, const json& v) {
  if (v.is_string()) return v.get<std::string>();
  if (v.is_number_integer()) return std::to_string(v.get<long long>());
  if (v.is_number()) {
    std::string s;
    AppendShortest(s, v.get<double>());
    return s;
  }
  throw DesignError("--" + key + ": expected a number or text, got " + std::string(v.type_name()));
}

void CheckPalette(const std::string& name) {
  const auto names = PaletteNames();
  if (std::find(names.begin(), names.end(), name) != names.end()) return;
  std::string list;
  for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
  throw DesignError("--palette: the studio takes a built-in palette (" + list + ")");
}

void AddOverrides(const json& list, std::vector<std::string>& args) {
  if (!list.is_array()) throw DesignError("--override: \"overrides\" must be a list");
  for (const auto& o : list) {
    if (!o.is_object() || !o.contains("piece") || !o.contains("glass"))
      throw DesignError("--override: each override needs \"piece\" and \"glass\"");
    args.push_back("--override");
    args.push_back(Text("override", o["piece"]) + "=" + Text("override", o["glass"]));
  }
}

}  // namespace

std::vector<std::string> DesignToArgs(const std::string& design_json, const std::string& photo_path) {
  const json d = json::parse(design_json, nullptr, false);
  if (d.is_discarded()) throw DesignError("design: not valid JSON");
  if (!d.is_object()) throw DesignError("design: expected a JSON object");
  std::vector<std::string> args = {"window"};
  bool photo = false;
  for (auto it = d.begin(); it != d.end(); ++it) {
    const std::string& key = it.key();
    if (key == "overrides") {
      AddOverrides(*it, args);
    } else if (key == "photo") {
      if (!it->is_boolean()) throw DesignError("--photo: \"photo\" must be true or false");
      photo = it->get<bool>();
    } else if (SwitchFlags().count(key)) {
      if (!it->is_boolean()) throw DesignError("--" + key + ": must be true or false");
      if (it->get<bool>()) args.push_back("--" + key);
    } else if (ValueFlags().count(key)) {
      const std::string value = Text(key, *it);
      if (key == "palette" && !value.empty()) CheckPalette(value);
      if (key == "print" && value.empty()) continue;
      args.push_back("--" + key);
      args.push_back(value);
    } else {
      throw DesignError("design: unknown field '" + key.substr(0, 40) + "'");
    }
  }
  if (photo) {
    if (photo_path.empty()) throw DesignError("--photo: this tab has no photo (upload one first)");
    args.push_back("--photo");
    args.push_back(photo_path);
  }
  return args;
}

std::string DesignFromLayoutJson(const std::string& layout_json) {
  const json j = json::parse(layout_json, nullptr, false);
  if (j.is_discarded() || !j.is_object() || !j.contains("args") || !j["args"].is_array())
    throw DesignError("--design: not a NAME.json written by glassgen window (no \"args\")");
  json d = json::object();
  const json& a = j["args"];
  for (size_t k = 0; k < a.size(); ++k) {
    if (!a[k].is_string()) throw DesignError("--design: \"args\" holds a non-string");
    std::string flag = a[k].get<std::string>();
    if (flag.rfind("--", 0) != 0) continue;
    flag = flag.substr(2);
    if (flag == "photo") {
      d["photo"] = true;
      ++k;
    } else if (SwitchFlags().count(flag)) {
      d[flag] = true;
    } else if (flag == "max-cells" || flag == "max-memory") {
      ++k;  // the studio's own budget, set again on every run
    } else if (ValueFlags().count(flag) && k + 1 < a.size() && a[k + 1].is_string()) {
      d[flag] = a[++k].get<std::string>();
    } else {
      throw DesignError("--design: the studio cannot set --" + flag.substr(0, 40));
    }
  }
  if (j.contains("overrides")) d["overrides"] = j["overrides"];
  return d.dump();
}

}  // namespace glassgen::studio
