// NAME.inc's header is derived from what its sections declare
// (export/inc_writer.h): a section's new #declare is listed without anyone
// typing it, #local temporaries are not, and a generated window lists
// exactly what it and NAME_came.inc declare.
#include <gtest/gtest.h>

#include <regex>
#include <set>
#include <string>

#include "export/inc_writer.h"
#include "geom/outline.h"
#include "support/support.h"

namespace glassgen {
namespace {

Layout SmallLayout() {
  Lattice l;
  l.cell_w = l.cell_h = 60;
  return ComputeCells(MakeOutline(OutlineKind::Rect, 200, 150, 0.05), l);
}

TEST(IncWriter, ListsWhatTheSectionsDeclare) {
  const std::string sdl =
      "#declare N_Foo = 1;\n"
      "#ifndef(N_Bar) #declare N_Bar = 2; #end\n"
      "#macro N_Map(A, B)\n  #local N_Tmp = A;\n  #declare N_Foo = N_Tmp + B;\n#end\n";
  const std::string inc =
      IncludeFile("N", "glassgen window --name N", SmallLayout(), {{sdl, "N_data.inc", "#declare N_Data = array[1] {0};\n"}});
  EXPECT_NE(inc.find("//   N_Width, N_Height, N_Cells\n"), std::string::npos) << inc;
  EXPECT_NE(inc.find("//   N_Foo, N_Bar, N_Map(A, B), from N_data.inc: N_Data\n"), std::string::npos) << inc;
  EXPECT_NE(inc.find("// ---- N_Foo, N_Bar, N_Map(A, B), from N_data.inc: N_Data\n"), std::string::npos) << inc;
  EXPECT_EQ(inc.find("N_Tmp,"), std::string::npos) << "a #local is no part of the contents:\n" << inc;
  // Only N_Bar may come from the scene.
  const size_t keep = inc.find("then keeps the scene's:\n");
  ASSERT_NE(keep, std::string::npos) << inc;
  EXPECT_EQ(inc.compare(keep + 24, 11, "//   N_Bar\n"), 0) << inc;
}

TEST(IncWriter, WithNothingOverridableSaysNothingOfIt) {
  const std::string inc = IncludeFile("N", "glassgen", SmallLayout(), {{"#declare N_Foo = 1;\n", "", ""}});
  EXPECT_EQ(inc.find("A scene may declare"), std::string::npos) << inc;
}

TEST(IncWriter, DeclaredIdsSkipLocalsAndRepeats) {
  EXPECT_EQ(DeclaredIds("#declare A = 1; #local B = 2; #declare A = 3; #macro M() #end"),
            (std::vector<std::string>{"A", "M()"}));
  EXPECT_EQ(OverridableIds("#ifndef(A) #declare A = 1; #end #ifndef(B) #declare C = 1; #end"),
            (std::vector<std::string>{"A"}));
}

// Every identifier a generated NAME.inc and its data files (NAME_came.inc,
// NAME_glass.inc) declare (but the guard's own) is in the Contents list, and
// nothing else is.
TEST(IncContents, AGeneratedWindowListsExactlyWhatItDeclares) {
  glassgen_test::Scratch s("inc_contents");
  auto r = glassgen_test::Glassgen(
      {"window", "--name", "W", "--outline", "arch", "--size", "300x450", "--cell", "60", "--formats", "inc,png",
       "--max-screen-px", "100", "--out", s.path(), "-q"});
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string inc = glassgen_test::Slurp(s / "W.inc"), data = glassgen_test::Slurp(s / "W_came.inc"),
                    glass = glassgen_test::Slurp(s / "W_glass.inc");
  ASSERT_FALSE(data.empty());
  ASSERT_FALSE(glass.empty());
  std::set<std::string> declared, listed;
  const std::regex decl(R"(#(?:declare|macro) (W[A-Za-z_0-9]*))");
  for (const std::string* text : {&inc, &data, &glass})
    for (std::sregex_iterator it(text->begin(), text->end(), decl), end; it != end; ++it) declared.insert((*it)[1]);
  declared.erase("W_Inc_Temp");
  const std::string contents = inc.substr(0, inc.find("// A scene may declare"));
  const std::regex id(R"(\b(W(?:_[A-Za-z0-9_]*)?)\b)");
  const std::string ids = contents.substr(contents.find("// Contents:"));
  for (std::sregex_iterator it(ids.begin(), ids.end(), id), end; it != end; ++it)
    if ((*it)[1] != "W_came" && (*it)[1] != "W_glass") listed.insert((*it)[1]);
  EXPECT_EQ(declared, listed);
}

}  // namespace
}  // namespace glassgen
