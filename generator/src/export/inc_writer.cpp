// NAME.inc (inc_writer.h).
#include "export/inc_writer.h"

#include <algorithm>
#include <cctype>

#include "util/format.h"

namespace glassgen {

namespace {

// "// " + prefix + the comma-separated list, wrapped before 100 columns.
std::string CommentList(const std::string& prefix, const std::string& list) {
  std::string out = "// " + prefix, line;
  size_t width = out.size();
  for (size_t a = 0; a < list.size();) {
    size_t b = list.find(", ", a);
    std::string item = list.substr(a, b == std::string::npos ? std::string::npos : b - a + 1);
    a = b == std::string::npos ? list.size() : b + 2;
    if (width + item.size() + 1 > 99 && width > prefix.size() + 3) {
      out += "\n//     ";
      width = 8;
    } else if (width > prefix.size() + 3) {
      out += ' ', ++width;
    }
    out += item;
    width += item.size();
  }
  return out + "\n";
}

bool IdChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

// The identifier at `at` (after spaces), and where it ends.
std::string IdAt(const std::string& s, size_t& at) {
  while (at < s.size() && (s[at] == ' ' || s[at] == '\t' || s[at] == '\n')) ++at;
  const size_t a = at;
  while (at < s.size() && IdChar(s[at])) ++at;
  return s.substr(a, at - a);
}

void AddOnce(std::vector<std::string>& ids, std::string id) {
  if (!id.empty() && std::find(ids.begin(), ids.end(), id) == ids.end()) ids.push_back(std::move(id));
}

// "A, B, C".
std::string Joined(const std::vector<std::string>& ids) {
  std::string s;
  for (const std::string& id : ids) s += (s.empty() ? "" : ", ") + id;
  return s;
}

// The Contents entry of a section: its identifiers, then its data file's.
std::string SectionIds(const IncSection& sec) {
  std::string s = Joined(DeclaredIds(sec.text));
  if (!sec.data_file.empty()) s += ", from " + sec.data_file + ": " + Joined(DeclaredIds(sec.data_text));
  return s;
}

}  // namespace

std::vector<std::string> DeclaredIds(const std::string& sdl) {
  std::vector<std::string> ids;
  for (size_t at = sdl.find('#'); at != std::string::npos; at = sdl.find('#', at)) {
    ++at;
    if (sdl.compare(at, 8, "declare ") == 0) {
      at += 8;
      AddOnce(ids, IdAt(sdl, at));
    } else if (sdl.compare(at, 6, "macro ") == 0) {
      at += 6;
      std::string id = IdAt(sdl, at);
      const size_t close = sdl.find(')', at);
      if (at < sdl.size() && sdl[at] == '(' && close != std::string::npos) id += sdl.substr(at, close + 1 - at);
      AddOnce(ids, std::move(id));
    }
  }
  return ids;
}

std::vector<std::string> OverridableIds(const std::string& sdl) {
  std::vector<std::string> ids;
  for (size_t at = sdl.find("#ifndef("); at != std::string::npos; at = sdl.find("#ifndef(", at)) {
    at += 8;
    const std::string id = IdAt(sdl, at);
    if (at >= sdl.size() || sdl[at] != ')') continue;
    size_t next = at + 1;
    IdAt(sdl, next);  // spaces
    if (sdl.compare(next, 9, "#declare ") != 0) continue;
    next += 9;
    if (IdAt(sdl, next) == id) AddOnce(ids, id);
  }
  return ids;
}

std::string IncludeFile(const std::string& n, const std::string& command_line, const Layout& layout,
                        const std::vector<IncSection>& sections) {
  std::string size;  // the writer's own section
  size += "#declare " + n + "_Width = " + Shortest(layout.outline.width) + ";\n";
  size += "#declare " + n + "_Height = " + Shortest(layout.outline.height) + ";\n";
  size += "#declare " + n + "_Cells = " + std::to_string(layout.subdivision.cell_count()) + ";\n";
  std::vector<std::string> overridable;
  for (const auto& sec : sections)
    for (std::string& id : OverridableIds(sec.text)) AddOnce(overridable, std::move(id));

  std::string s;
  s += "// " + n + ".inc: a stained-glass window made by glassgen " GLASSGEN_VERSION "\n";
  s += "// Command: " + command_line + "\n";
  s += "// Units: millimetres; window in the x-y plane, lower-left corner at the origin,\n";
  s += "// glass facing -z. Place it with the macros in stainedglass.inc (included here:\n";
  s += "// POV-Ray finds it through the Library_Path that make install prints).\n";
  s += "// Contents:\n";
  s += CommentList("  ", Joined(DeclaredIds(size)));
  for (const auto& sec : sections) s += CommentList("  ", SectionIds(sec));
  if (!overridable.empty()) {
    s += "// A scene may declare any of these first (each default is at its #ifndef below);\n";
    s += "// " + n + ".inc then keeps the scene's:\n";
    s += CommentList("  ", Joined(overridable));
    s += "// Everything else is always declared here.\n";
  }
  s += "\n#ifndef(" + n + "_Inc_Temp)\n#declare " + n + "_Inc_Temp = version;\n#version 3.7;\n";
  s += "#ifdef(View_POV_Include_Stack) #debug \"including " + n + ".inc\\n\" #end\n";
  s += "#include \"stainedglass.inc\"\n\n";
  s += size;
  for (const auto& sec : sections) s += "\n" + CommentList("---- ", SectionIds(sec)) + sec.text;
  s += "\n#version " + n + "_Inc_Temp;\n#end\n";
  return s;
}

}  // namespace glassgen
