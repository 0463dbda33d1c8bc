// NAME.inc (inc_writer.h).
#include "export/inc_writer.h"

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

}  // namespace

std::string IncludeFile(const std::string& n, const std::string& command_line, const Layout& layout,
                        const std::vector<IncSection>& sections) {
  std::string s;
  s += "// " + n + ".inc: a stained-glass window made by glassgen " GLASSGEN_VERSION "\n";
  s += "// Command: " + command_line + "\n";
  s += "// Units: millimetres; window in the x-y plane, lower-left corner at the origin,\n";
  s += "// glass facing -z. Place it with the macros in stainedglass.inc (included here:\n";
  s += "// POV-Ray finds it through the Library_Path that make install prints).\n";
  s += "// Contents:\n";
  s += "//   " + n + "_Width, " + n + "_Height, " + n + "_Cells\n";
  for (const auto& sec : sections) s += CommentList("  ", sec.title);
  s += "// A scene may declare any of these first; " + n + ".inc then keeps the scene's:\n";
  s += "//   " + n + "_Texture      the glass (default: the image layers with the four below)\n";
  s += "//   " + n + "_Finish, " + n + "_Lead_Finish, " + n + "_Lead_Color, " + n + "_Clear_Color\n";
  s += "//                        (default: stainedglass.inc's SG_F_Glass, SG_F_Lead, SG_C_Lead, SG_C_Clear)\n";
  s += "//   " + n + "_Came_Texture the came (default: SG_T_Lead)\n";
  s += "// Everything else is always declared here.\n";
  s += "\n#ifndef(" + n + "_Inc_Temp)\n#declare " + n + "_Inc_Temp = version;\n#version 3.7;\n";
  s += "#ifdef(View_POV_Include_Stack) #debug \"including " + n + ".inc\\n\" #end\n";
  s += "#include \"stainedglass.inc\"\n\n";
  s += "#declare " + n + "_Width = " + Shortest(layout.outline.width) + ";\n";
  s += "#declare " + n + "_Height = " + Shortest(layout.outline.height) + ";\n";
  s += "#declare " + n + "_Cells = " + std::to_string(layout.subdivision.cell_count()) + ";\n";
  for (const auto& sec : sections) s += "\n" + CommentList("---- ", sec.title) + sec.text;
  s += "\n#version " + n + "_Inc_Temp;\n#end\n";
  return s;
}

}  // namespace glassgen
