// Every vertex shared by two cells is one vertex: NAME.json of every hard case
// read by an independent parser (Python's json, tests/tools/shared_vertices.py)
// has polygon[k] == vertices[ring[k]] bit for bit, twins between the same ids,
// and no point that appears with two bit patterns.
#include <gtest/gtest.h>

#include <cctype>
#include <string>

#include "support/hard_cases.h"
#include "support/support.h"

namespace {

using Case = glassgen_test::HardCase;

class SharedVertices : public ::testing::TestWithParam<Case> {};

TEST_P(SharedVertices, OneBitPatternPerPointAndRingsMatchPolygons) {
  const Case& c = GetParam();
  glassgen_test::Scratch dir("shared");
  glassgen_test::RunOptions o;
  o.merge_stderr = true;
  const std::string args = "window -q --came 0 --formats json --name T --out " + dir.path() + " " + c.Args();
  auto run = glassgen_test::Glassgen(glassgen_test::Words(args), o);
  ASSERT_EQ(run.code, 0) << c.name << ": " << run.out;
  // Debian's python3 (the test packages): a version manager's `python3` shim
  // on PATH costs ten times the script's own start-up.
  const std::string script = GLASSGEN_SOURCE_DIR "/tests/tools/shared_vertices.py";
  auto check = glassgen_test::Run({"/usr/bin/python3", script, dir / "T.json"}, o);
  EXPECT_EQ(check.code, 0) << c.name << ": " << check.out;
  EXPECT_NE(check.out.find(" 0 problems"), std::string::npos) << check.out;
}

INSTANTIATE_TEST_SUITE_P(HardCases, SharedVertices, ::testing::ValuesIn(glassgen_test::kHardCases),
                         [](const auto& info) { return glassgen_test::HardCaseTestName(info.param); });

}  // namespace
