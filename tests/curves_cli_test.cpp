// --lines curved through the command line: verify checks the curved layout
// as a planar subdivision (and the cells against CGAL); NAME.json, NAME.svg,
// NAME.dxf, NAME_pattern.pdf and the BOM read back by independent readers
// (tests/tools/curves_check.py: Python's json, svgelements, ezdxf, poppler)
// agree with the shared curves; --fix-small leaves no flag; --curve 0 is the
// straight window byte for byte; the bytes do not depend on --threads.
#include <gtest/gtest.h>

#include <algorithm>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "support/support.h"

namespace {

using glassgen_test::Slurp;

std::string BuildDir() {
  std::string bin = GLASSGEN_BIN;  // BUILD/bin/glassgen
  return bin.substr(0, bin.rfind("/bin/"));
}

// The venv `make test` makes holds svgelements and ezdxf 1.4.
std::string Python() { return BuildDir() + "/venv/bin/python"; }

struct Case {
  const char* name;
  std::vector<std::string> args;
  double joint = 0.8, border = 7.15;  // the templates' allowances
};

const Case kCases[] = {
    {"jitter1", {"--jitter", "1", "--seed", "3"}},
    {"jitter0_r12", {"--jitter", "0", "--dxf-version", "r12"}},
    {"small_cells", {"--cell", "30", "--min-piece", "100", "--min-width", "8"}},
    {"huge_cells", {"--cell", "250"}},
    {"arch", {"--outline", "arch"}},
    {"lancet", {"--outline", "lancet", "--size", "300x900"}},
    {"rose", {"--outline", "rose", "--size", "600"}},
    {"foil", {"--joining", "foil"}, 0.4, 7.15},
    {"curve1", {"--curve", "1", "--seed", "9"}},
};

void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

class CurvedWindow : public ::testing::TestWithParam<Case> {};

TEST_P(CurvedWindow, VerifiesAndEveryReaderAgreesWithTheCurves) {
  const Case& c = GetParam();
  const std::string dir = glassgen_test::ScratchDir("curved");
  std::vector<std::string> args = {"window", "--name", "W", "--lines", "curved", "--formats", "json,svg,dxf,pdf,bom",
                                   "--out", dir};
  args.insert(args.end(), c.args.begin(), c.args.end());
  for (const char* flag : {"--size", "--cell"})  // unless the case sets them: 400x600, 60 mm cells
    if (std::find(c.args.begin(), c.args.end(), flag) == c.args.end())
      args.insert(args.end(), {flag, std::string(flag) == "--size" ? "400x600" : "60"});
  const auto run = glassgen_test::Glassgen(args);
  ASSERT_EQ(run.code, 0) << run.err;
  EXPECT_NE(run.out.find("curved lines: "), std::string::npos) << run.out;
  const auto verify = glassgen_test::Glassgen({"verify", dir + "/W.json"});
  EXPECT_EQ(verify.code, 0) << verify.out << verify.err;
  EXPECT_NE(verify.out.find("0 crossings, 0 rings not simple, 0 out of band"), std::string::npos) << verify.out;

  const nlohmann::json j = nlohmann::json::parse(Slurp(dir + "/W.json"));
  // --fix-small (auto: nudge) leaves no piece flagged.
  const auto& cut = j.at("cuttability");
  for (const char* k : {"small", "narrow", "acute", "tight_curves", "deep_curves", "necks"})
    EXPECT_EQ(cut.at(k).get<int>(), 0) << k;
  EXPECT_GT(j.at("lines").at("curves").get<int>(), 0);

  if (!glassgen_test::Exists(Python())) GTEST_SKIP() << "no " << Python() << " (make test makes it)";
  const auto check = glassgen_test::Run({Python(), std::string(GLASSGEN_SOURCE_DIR) + "/tests/tools/curves_check.py",
                                         dir, "W", std::to_string(c.joint), std::to_string(c.border)});
  ASSERT_EQ(check.code, 0) << check.out << check.err;
  const nlohmann::json r = nlohmann::json::parse(check.out);
  EXPECT_EQ(r.at("curves_with_two_cells"), r.at("curves"));
  EXPECT_LE(r.at("max_bulge").get<double>(), 1.0);
  EXPECT_LT(r.at("curved_area_diff_mm2").get<double>(), 1e-6);
  EXPECT_LT(r.at("area_sum_rel_error").get<double>(), 1e-12);
  // SVG: arcs, not many small segments; on the templates and inset exactly.
  EXPECT_GT(r.at("svg_arc_commands").get<int>(), 0);
  EXPECT_LE(r.at("svg_segments").get<int>(), 3 * r.at("svg_arc_commands").get<int>() + 8 * r.at("svg_cut_paths").get<int>());
  EXPECT_LT(r.at("svg_off_template_mm").get<double>(), 1e-9);
  EXPECT_LT(r.at("svg_inset_error_mm").get<double>(), 1e-6);
  // DXF: audit clean, bulges read back bit for bit.
  EXPECT_EQ(r.at("dxf_errors"), 0);
  EXPECT_EQ(r.at("dxf_fixes"), 0);
  EXPECT_EQ(r.at("dxf_bulged_polylines_equal"), r.at("dxf_polylines"));
  EXPECT_GT(r.at("dxf_nonzero_bulges").get<int>(), 0);
  // PDF: vector curves; BOM: the templates' curved areas (CSV rounds to 1e-6 m2).
  EXPECT_GT(r.at("pdf_curve_commands").get<int>(), 0);
  EXPECT_LT(r.at("bom_glass_rel_diff").get<double>(), 1e-4);
}

INSTANTIATE_TEST_SUITE_P(Cases, CurvedWindow, ::testing::ValuesIn(kCases),
                         [](const auto& info) { return std::string(info.param.name); });

// --curve 0 runs the curved path and bends nothing: the straight files, but
// for NAME.json's "lines" record of what was asked.
TEST(CurvedLines, CurveZeroIsTheStraightWindowByteForByte) {
  const std::string a = glassgen_test::ScratchDir("straight"), b = glassgen_test::ScratchDir("curve0");
  const std::vector<std::string> common = {"window", "--name", "W", "--size", "300x400", "--cell", "50",
                                           "--formats", "json,svg,dxf,pdf,bom"};
  auto args = common;
  args.insert(args.end(), {"--out", a});
  ASSERT_EQ(glassgen_test::Glassgen(args).code, 0);
  args = common;
  args.insert(args.end(), {"--out", b, "--lines", "curved", "--curve", "0"});
  ASSERT_EQ(glassgen_test::Glassgen(args).code, 0);
  for (const char* f : {"W.svg", "W.dxf", "W_pattern.pdf", "W_bom.csv"}) EXPECT_EQ(Slurp(a + "/" + f), Slurp(b + "/" + f)) << f;
  // NAME.json's "args" records the flags as given, so it differs by the two asked for.
  const auto erase_line = [](std::string& json, const std::string& start) {
    const size_t at = json.find(start);
    if (at != std::string::npos) json.erase(at, json.find('\n', at + 1) - at);
    return at != std::string::npos;
  };
  std::string straight = Slurp(a + "/W.json"), curved = Slurp(b + "/W.json");
  ASSERT_TRUE(erase_line(curved, "\n \"lines\": {\"kind\": \"curved\", \"curve\": 0, \"curves\": 0,"));
  ASSERT_TRUE(erase_line(straight, "\n \"args\": ["));
  ASSERT_TRUE(erase_line(curved, "\n \"args\": ["));
  EXPECT_EQ(straight, curved);
}

TEST(CurvedLines, BytesDoNotDependOnThreads) {
  std::vector<std::string> out;
  for (const char* threads : {"1", "2"}) {
    const std::string d = glassgen_test::ScratchDir("threads");
    ASSERT_EQ(glassgen_test::Glassgen({"window", "--name", "W", "--size", "400x500", "--cell", "40", "--lines",
                                       "curved", "--formats", "json,svg,dxf", "--threads", threads, "--out", d})
                  .code,
              0);
    out.push_back(Slurp(d + "/W.json") + Slurp(d + "/W.svg") + Slurp(d + "/W.dxf"));
  }
  EXPECT_EQ(out[0], out[1]);
}

// A file whose curve was moved across its neighbour is no planar subdivision.
TEST(CurvedLines, VerifyRefusesCrossingCurvesAndTheReaderBadOnes) {
  const std::string d = glassgen_test::ScratchDir("tamper");
  ASSERT_EQ(glassgen_test::Glassgen({"window", "--name", "W", "--size", "300x400", "--cell", "50", "--lines", "curved",
                                     "--out", d})
                .code,
            0);
  nlohmann::json j = nlohmann::json::parse(Slurp(d + "/W.json"));
  // A half circle on an interior curve bows far out of its band and across its cells' other edges.
  nlohmann::json bent = j;
  for (auto& b : bent.at("curves").at(5).at("bulges")) b = 1.0;
  glassgen_test::WriteFile(d + "/bent.json", bent.dump());
  const auto v = glassgen_test::Glassgen({"verify", d + "/bent.json"});
  EXPECT_EQ(v.code, 1) << v.out << v.err;
  EXPECT_NE(v.err.find("not a valid curved subdivision"), std::string::npos) << v.err;
  // Beyond a half circle, or on the wrong cells: the reader refuses it (exit 2, naming the curve).
  nlohmann::json wide = j;
  wide.at("curves").at(0).at("bulges").at(0) = 1.5;
  glassgen_test::WriteFile(d + "/wide.json", wide.dump());
  auto r = glassgen_test::Glassgen({"verify", d + "/wide.json"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("curve 0"), std::string::npos) << r.err;
  nlohmann::json moved = j;
  moved.at("curves").at(0).at("cells").at(0) = moved.at("curves").at(0).at("cells").at(0).get<int>() + 1;
  glassgen_test::WriteFile(d + "/moved.json", moved.dump());
  r = glassgen_test::Glassgen({"verify", d + "/moved.json"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("curve 0"), std::string::npos) << r.err;
}

}  // namespace
