// `make bench QUICK=1` keeps working: runs generator/bench/run.sh in quick
// mode into a temp dir and checks that the report, its headline table and
// its plots were written. Never checks timings (the machine is shared).
// The other engineers' benchmark section ("others": layers_bench and
// came_repr.sh) is not run here; `make bench` runs it. QUICK renders at
// thumbnail sizes (the report's structure, tables and plots are what is
// checked here, not its numbers).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "support/support.h"

namespace {

using glassgen_test::Slurp;

bool IsPng(const std::string& path) {
  std::string s = Slurp(path);
  return s.size() > 1000 && s.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0;
}

// The bench's sections run as four ctest tests (BENCH_ONLY), side by side
// with the rest of the suite: one run of all of them in a row was the
// suite's longest test by far (25 s of mostly POV-Ray start-up waits).
struct Part {
  const char* name;
  const char* only;                      // BENCH_ONLY: report.py's section functions
  std::vector<const char*> titles;       // section headings the report must have
  std::vector<const char*> plots;        // PNGs the report shows
  std::vector<const char*> pictures;     // PNGs written beside it
  bool headline_table = false;           // the cells' table on top of the report
};

const std::vector<const char*> kSections = {"anchor", "cells", "scaling", "render", "others", "crackle", "photo", "nudge",
                                            "nest", "curves", "studio"};

class BenchQuick : public ::testing::TestWithParam<Part> {};

TEST_P(BenchQuick, WritesReportAndPlots) {
  const Part& part = GetParam();
  const std::string bin = GLASSGEN_BIN;                       // BUILD/bin/glassgen
  const std::string build = bin.substr(0, bin.rfind("/bin/"));  // BUILD
  glassgen_test::Scratch scratch(std::string("bench_quick_") + part.name);
  const std::string out = scratch.path();
  glassgen_test::RunOptions o;
  o.merge_stderr = true;
  o.env = {"QUICK=1", std::string("BENCH_ONLY=") + part.only, "BUILD=" + build, "BENCH_OUT=" + out};
  auto run = glassgen_test::Run({GLASSGEN_SOURCE_DIR "/generator/bench/run.sh"}, o);
  const std::string& log = run.out;
  ASSERT_EQ(run.code, 0) << log;
  const std::string report = Slurp(out + "/report.md");
  ASSERT_FALSE(report.empty()) << log;
  EXPECT_EQ(report.rfind("# glassgen benchmark report", 0), 0u);
  // The machine is named and the headline comes before any section.
  EXPECT_NE(report.find("Machine: **"), std::string::npos);
  const size_t headline = report.find("## Headline");
  ASSERT_NE(headline, std::string::npos);
  EXPECT_EQ(report.find("failed:"), std::string::npos) << report;
  // Every section this part runs was measured, with its plots and pictures;
  // every other one says it was skipped, and nothing else is unmeasured.
  for (const char* title : part.titles) {
    const size_t at = report.find(title);
    EXPECT_NE(at, std::string::npos) << title << "\n" << report;
    EXPECT_LT(headline, at) << title;
  }
  const std::string only = std::string(" ") + part.only + " ";
  size_t skipped = 0;
  for (const char* section : kSections) {
    const bool runs = only.find(std::string(" ") + section + " ") != std::string::npos;
    const size_t at = report.find(std::string("## ") + section + "\n\nnot measured: skipped");
    EXPECT_EQ(at == std::string::npos, runs) << section << (runs ? " ran but" : " did not run but") << " says so\n" << report;
    skipped += !runs;
  }
  size_t unmeasured = 0;
  for (size_t p = report.find("not measured:"); p != std::string::npos; p = report.find("not measured:", p + 1)) ++unmeasured;
  EXPECT_EQ(unmeasured, skipped) << "only the skipped sections may be unmeasured\n" << report;
  for (const char* png : part.plots) {
    EXPECT_TRUE(IsPng(out + "/" + png)) << png;
    EXPECT_NE(report.find("(" + std::string(png) + ")"), std::string::npos) << png << " is not in the report";
  }
  for (const char* png : part.pictures) EXPECT_TRUE(IsPng(out + "/" + png)) << png;
  if (!part.headline_table) return;
  // The headline table on top, two sizes each compared with CGAL, and the
  // printed headline is the report's.
  const size_t table = report.find("| cells | glassgen 1 thread | glassgen 2 threads | CGAL");
  const size_t first_section = report.find("## 0. Against minimal CGAL");
  ASSERT_NE(table, std::string::npos) << report;
  EXPECT_LT(headline, table);
  EXPECT_LT(table, first_section);
  EXPECT_NE(report.find("| 1e4 |"), std::string::npos);
  EXPECT_NE(report.find("| 1e5 |"), std::string::npos);
  EXPECT_EQ(report.find("| NO |"), std::string::npos) << "glassgen and CGAL disagree";
  EXPECT_NE(log.find("| cells | glassgen 1 thread"), std::string::npos);
}

INSTANTIATE_TEST_SUITE_P(
    Parts, BenchQuick,
    ::testing::Values(
        Part{"cells", "anchor cells scaling nudge",
             {"## 0. Against minimal CGAL", "## 1. Cells", "## 6. Scaling", "## Cuttable by construction"},
             {"cells_throughput.png", "scaling.png"},
             {},
             true},
        Part{"render", "render",
             {"## 2. Image-map resolution", "## 3. Antialiasing and quality presets"},
             {"map_resolution.png", "map_classes.png", "quality.png"},
             {"pane_reference.png", "pane_final_small.png", "pane_draft_small.png"}},
        Part{"crackle", "crackle",
             {"## 5. What a POV-Ray user writes instead"},
             {"crackle_flat.png", "crackle_lit.png", "ours_lit.png", "ours_lead_geometry.png"},
             {}},
        Part{"photo", "photo curves", {"## Photo windows", "## Curved lead lines"}, {"photo.png"}, {}},
        Part{"studio", "studio", {"## Studio preview latency"}, {}, {}}),
    [](const ::testing::TestParamInfo<Part>& i) { return std::string(i.param.name); });

}  // namespace
