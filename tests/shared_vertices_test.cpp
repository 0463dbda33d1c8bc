// Every vertex shared by two cells is one vertex: NAME.json of every hard case
// read by an independent parser (Python's json, tests/tools/shared_vertices.py)
// has polygon[k] == vertices[ring[k]] bit for bit, twins between the same ids,
// and no point that appears with two bit patterns.
#include <gtest/gtest.h>

#include <cctype>
#include <string>

#include "support/support.h"

namespace {

struct Case {
  const char* name;
  const char* args;
};

// The hard cases of cells_test and verify_cli_test, and every outline.
const Case kCases[] = {
    {"jitter0", "--outline rect --size 500x400 --cell 50 --jitter 0"},
    {"jitter1", "--outline rect --size 500x400 --cell 20 --jitter 1"},
    {"on_lattice_lines", "--outline rect --size 200x300 --cell 50 --jitter 0"},
    {"arch_jitter0", "--outline arch --size 400x600 --cell 50 --jitter 0"},
    {"lancet_jitter0", "--outline lancet --size 400x900 --cell 50 --jitter 0"},
    {"rose_jitter0", "--outline rose --size 600 --cell 40 --jitter 0"},
    {"arch", "--outline arch --size 500x1200 --cell 40 --seed 2"},
    {"lancet", "--outline lancet --size 400x1300 --cell 35 --jitter 0.8 --seed 3"},
    {"rose", "--outline rose --size 900 --cell 45 --seed 4"},
    {"origin_1e6", "--outline arch --size 300x500 --cell 10 --origin 1000000,1000000"},
    {"origin_1e12", "--outline rose --size 300 --cell 10 --origin 1000000000000,1000000000000"},
    {"cell_1e-3", "--outline rect --size 0.05x0.04 --cell 0.001 --tolerance 0.00001"},
    {"aspect_100", "--outline rect --size 3000x30 --cell 100x1"},
    {"aspect_0.01", "--outline rect --size 30x3000 --cell 1x100"},
    {"smaller_than_cell", "--outline lancet --size 20x40 --cell 50"},
    {"issue_618", "--size 500x700 --cell 25 --seed 7"},
};

class SharedVertices : public ::testing::TestWithParam<Case> {};

TEST_P(SharedVertices, OneBitPatternPerPointAndRingsMatchPolygons) {
  const Case& c = GetParam();
  glassgen_test::Scratch dir("shared");
  glassgen_test::RunOptions o;
  o.merge_stderr = true;
  const std::string args = "window -q --came 0 --formats json --name T --out " + dir.path() + " " + c.args;
  auto run = glassgen_test::Glassgen(glassgen_test::Words(args), o);
  ASSERT_EQ(run.code, 0) << c.name << ": " << run.out;
  // Debian's python3 (the test packages): a version manager's `python3` shim
  // on PATH costs ten times the script's own start-up.
  const std::string script = GLASSGEN_SOURCE_DIR "/tests/tools/shared_vertices.py";
  auto check = glassgen_test::Run({"/usr/bin/python3", script, dir / "T.json"}, o);
  EXPECT_EQ(check.code, 0) << c.name << ": " << check.out;
  EXPECT_NE(check.out.find(" 0 problems"), std::string::npos) << check.out;
}

INSTANTIATE_TEST_SUITE_P(HardCases, SharedVertices, ::testing::ValuesIn(kCases),
                         [](const auto& info) {
                           std::string n = info.param.name;
                           for (char& ch : n)
                             if (!isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           return n;
                         });

}  // namespace
