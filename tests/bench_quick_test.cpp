// `make bench QUICK=1` keeps working: runs generator/bench/run.sh in quick
// mode into a temp dir and checks that the report, its headline table and
// its plots were written. Never checks timings (the machine is shared).
// The other engineers' benchmark sections are skipped (BENCH_SKIP=others)
// to keep this test short; `make bench` runs them. QUICK renders at
// thumbnail sizes (the report's structure, tables and plots are what is
// checked here, not its numbers).
#include <gtest/gtest.h>

#include <string>

#include "support/support.h"

namespace {

using glassgen_test::Slurp;

bool IsPng(const std::string& path) {
  std::string s = Slurp(path);
  return s.size() > 1000 && s.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0;
}

TEST(BenchQuick, WritesReportAndPlots) {
  const std::string bin = GLASSGEN_BIN;                       // BUILD/bin/glassgen
  const std::string build = bin.substr(0, bin.rfind("/bin/"));  // BUILD
  glassgen_test::Scratch scratch("bench_quick");
  const std::string out = scratch.path();
  glassgen_test::RunOptions o;
  o.merge_stderr = true;
  o.env = {"QUICK=1", "BENCH_SKIP=others", "BUILD=" + build, "BENCH_OUT=" + out};
  auto run = glassgen_test::Run({GLASSGEN_SOURCE_DIR "/generator/bench/run.sh"}, o);
  const std::string& log = run.out;
  ASSERT_EQ(run.code, 0) << log;
  const std::string report = Slurp(out + "/report.md");
  ASSERT_FALSE(report.empty()) << log;
  EXPECT_EQ(report.rfind("# glassgen benchmark report", 0), 0u);
  // The machine is named and the headline table is on top, before any section.
  EXPECT_NE(report.find("Machine: **"), std::string::npos);
  const size_t headline = report.find("## Headline");
  const size_t table = report.find("| cells | glassgen 1 thread | glassgen 2 threads | CGAL");
  const size_t first_section = report.find("## 1. Cells");
  ASSERT_NE(headline, std::string::npos);
  ASSERT_NE(table, std::string::npos);
  ASSERT_NE(first_section, std::string::npos);
  EXPECT_LT(headline, table);
  EXPECT_LT(table, first_section);
  // Two measured sizes, each compared with CGAL.
  EXPECT_NE(report.find("| 1e4 |"), std::string::npos);
  EXPECT_NE(report.find("| 1e5 |"), std::string::npos);
  EXPECT_EQ(report.find("| NO |"), std::string::npos) << "glassgen and CGAL disagree";
  EXPECT_EQ(report.find("failed:"), std::string::npos) << report;
  // Every section that QUICK runs was measured, each with its plots and
  // pictures (QUICK renders them small: the checks do not depend on size).
  for (const char* section : {"## 0. Against minimal CGAL", "## 6. Scaling", "## 2. Image-map resolution",
                              "## 3. Antialiasing and quality presets", "## 5. What a POV-Ray user writes instead",
                              "## Photo windows"})
    EXPECT_NE(report.find(section), std::string::npos) << section;
  const size_t skipped = report.find("## others\n\nnot measured: skipped");
  EXPECT_NE(skipped, std::string::npos) << report;
  EXPECT_EQ(report.find("not measured:"), skipped + 11) << "only the skipped section may be unmeasured\n" << report;
  EXPECT_EQ(report.find("not measured:", skipped + 12), std::string::npos) << report;
  for (const char* png : {"cells_throughput.png", "scaling.png", "crackle_flat.png", "crackle_lit.png", "ours_lit.png",
                          "ours_lead_geometry.png", "map_resolution.png", "map_classes.png", "quality.png",
                          "photo.png"}) {
    EXPECT_TRUE(IsPng(out + "/" + png)) << png;
    EXPECT_NE(report.find("(" + std::string(png) + ")"), std::string::npos) << png << " is not in the report";
  }
  for (const char* png : {"pane_reference.png", "pane_final_small.png", "pane_draft_small.png"})
    EXPECT_TRUE(IsPng(out + "/" + png)) << png;
  // The printed headline is the report's.
  EXPECT_NE(log.find("| cells | glassgen 1 thread"), std::string::npos);
}

}  // namespace
