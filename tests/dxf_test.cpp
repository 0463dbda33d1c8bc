// NAME.dxf through real readers: ezdxf's readfile + audit() with
// 0 errors, 0 fixes and no reader warnings, for R2000 and R12, with the cut
// layer and with one layer per glass code; the polylines read back bitwise
// equal to the templates in NAME.json, closed, in numbering order, and the
// numbers as TEXT on NUMBERS. Readers: Debian's python3-ezdxf (0.18) and
// ezdxf 1.4 from PyPI in build/venv (`make test` installs it).
#include <gtest/gtest.h>

#include <sys/stat.h>

#include <iterator>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "support/support.h"

namespace {

using glassgen_test::Slurp;
using Poly = std::vector<std::vector<double>>;

using glassgen_test::Exists;

std::string BuildDir() {
  std::string bin = GLASSGEN_BIN;  // BUILD/bin/glassgen
  return bin.substr(0, bin.rfind("/bin/"));
}

// Pythons with ezdxf: Debian's, and the venv's when `make test` made it.
std::vector<std::string> Readers() {
  std::vector<std::string> r = {"/usr/bin/python3"};
  const std::string venv = BuildDir() + "/venv/bin/python";
  if (Exists(venv)) r.push_back(venv);
  return r;
}

struct Case {
  const char* version;  // --dxf-version
  const char* layers;   // --dxf-layers
};
// gtest prints a parameter with PrintTo in failure messages (not its bytes).
void PrintTo(const Case& c, std::ostream* os) { *os << "--dxf-version " << c.version << " --dxf-layers " << c.layers; }
const Case kCases[] = {{"2000", "cut"}, {"2000", "glass"}, {"r12", "cut"}, {"r12", "glass"}};

size_t CaseIndex(const Case& c) {
  size_t k = 0;
  while (k + 1 < std::size(kCases) && !(std::string(kCases[k].version) == c.version &&
                                          std::string(kCases[k].layers) == c.layers))
    ++k;
  return k;
}
std::string CaseDir(const std::string& root, const Case& c) { return root + "/" + c.version + "_" + c.layers; }

// What the suite shares: every case's window, written once, and every
// reader's audit of all four files from one python run per reader
// (importing ezdxf is most of a reader's CPU time). The suite runs as one
// ctest test (tests/CMakeLists.txt: dxf_test_GROUPED).
struct Audits {
  std::string root;                 // CaseDir(root, case)/Pane.{dxf,json}
  std::vector<std::string> errors;  // a glassgen run or a reader that failed
  std::map<std::string, std::vector<std::string>> lines;  // reader -> one JSON line per case
};

Audits RunAll() {
  Audits a;
  a.root = glassgen_test::ScratchDir("dxf");
  std::vector<glassgen_test::Child> runs;
  for (const Case& c : kCases) {
    const std::string dir = CaseDir(a.root, c);
    mkdir(dir.c_str(), 0755);
    runs.push_back(glassgen_test::Spawn(
        glassgen_test::GlassgenArgv({"window", "--name", "Pane", "--size", "300x400", "--cell", "40", "--jitter", "1",
                                     "--seed", "4", "--came-style", "none", "--formats", "dxf,json", "--dxf-version",
                                     c.version, "--dxf-layers", c.layers}),
        {dir, 60}));
  }
  std::vector<std::string> args = {std::string(GLASSGEN_SOURCE_DIR) + "/tests/tools/dxf_audit.py"};
  for (size_t k = 0; k < runs.size(); ++k) {
    auto r = glassgen_test::Wait(runs[k], 60);
    if (r.code != 0) a.errors.push_back("glassgen (" + CaseDir(a.root, kCases[k]) + "): " + r.err);
    args.push_back(CaseDir(a.root, kCases[k]) + "/Pane.dxf");
  }
  for (const std::string& py : Readers()) {
    std::vector<std::string> argv = {py};
    argv.insert(argv.end(), args.begin(), args.end());
    glassgen_test::RunOptions o;
    o.merge_stderr = true;
    auto r = glassgen_test::Run(argv, o);
    std::vector<std::string> lines;
    std::stringstream ss(r.out);
    for (std::string line; std::getline(ss, line);) lines.push_back(line);
    if (r.code != 0 || lines.size() != std::size(kCases))
      a.errors.push_back(py + " (exit " + std::to_string(r.code) + "): " + r.out);
    a.lines[py] = lines;
  }
  return a;
}

class DxfReaders : public ::testing::TestWithParam<Case> {
 protected:
  static void SetUpTestSuite() { audits_ = std::make_unique<Audits>(RunAll()); }
  static void TearDownTestSuite() {  // kept for inspection when a case failed
    const auto* suite = ::testing::UnitTest::GetInstance()->current_test_suite();
    if (suite && !suite->Failed()) glassgen_test::RemoveTree(audits_->root);
    audits_.reset();
  }
  static std::unique_ptr<Audits> audits_;  // NOLINT: gtest's suite-wide state (set up once, read by the cases)
};
std::unique_ptr<Audits> DxfReaders::audits_;

TEST_P(DxfReaders, AuditCleanAndPolygonsReadBack) {
  const Case c = GetParam();
  const Audits& a = *audits_;
  ASSERT_TRUE(a.errors.empty()) << a.errors.front();
  const std::string dir = CaseDir(a.root, c);
  auto layout = nlohmann::json::parse(Slurp(dir + "/Pane.json"));
  // Expected: cut templates per layer in numbering order, and all numbers.
  std::map<int, std::pair<std::string, Poly>> by_number;
  for (const auto& cell : layout["cells"]) {
    if (!cell.contains("cut") || cell["piece"].get<int>() == 0) continue;
    const std::string layer = std::string(c.layers) == "glass" ? "CUT_" + cell["code"].get<std::string>() : "CUT";
    by_number[cell["piece"].get<int>()] = {layer, cell["cut"].get<Poly>()};
  }
  ASSERT_GT(by_number.size(), 50u);
  std::map<std::string, std::vector<Poly>> expected;
  for (const auto& [n, lp] : by_number) expected[lp.first].push_back(lp.second);
  if (std::string(c.layers) == "glass") {
    EXPECT_GT(expected.size(), 2u) << "one layer per glass code";
  }

  for (const std::string& py : Readers()) {
    SCOPED_TRACE(py);
    auto j = nlohmann::json::parse(a.lines.at(py).at(CaseIndex(c)));
    SCOPED_TRACE("ezdxf " + j["ezdxf"].get<std::string>());
    const bool r12 = std::string(c.version) == "r12";
    EXPECT_EQ(j["version"], r12 ? "AC1009" : "AC1015");
    if (r12) {
      EXPECT_TRUE(j["insunits"].is_null());
    } else {
      EXPECT_EQ(j["insunits"], 4);
    }
    EXPECT_EQ(j["errors"].size(), 0u) << j["errors"].dump();
    EXPECT_EQ(j["fixes"].size(), 0u) << j["fixes"].dump();
    EXPECT_EQ(j["warnings"].size(), 0u) << j["warnings"].dump();
    for (const auto& [layer, polys] : expected) {
      SCOPED_TRACE(layer);
      ASSERT_TRUE(j["layers"].contains(layer));
      EXPECT_NE(j["layer_table"].dump().find("\"" + layer + "\""), std::string::npos);
      const auto& got = j["layers"][layer];
      EXPECT_EQ(got["open"], 0);
      ASSERT_EQ(got["polylines"].size(), polys.size());
      for (size_t k = 0; k < polys.size(); ++k)  // shortest round-trip both ways: bitwise equal
        EXPECT_EQ(got["polylines"][k].get<Poly>(), polys[k]) << "polyline " << k;
    }
    // Nothing else is cut: every polyline is on a cut layer we expect.
    for (auto it = j["layers"].begin(); it != j["layers"].end(); ++it)
      if (!it.value()["polylines"].empty()) {
        EXPECT_TRUE(expected.count(it.key())) << it.key();
      }
    ASSERT_TRUE(j["layers"].contains("NUMBERS"));
    EXPECT_EQ(j["layers"]["NUMBERS"]["texts"].size(), by_number.size());
    EXPECT_EQ(j["layers"]["NUMBERS"]["texts"][0], "1");
  }
  if (Readers().size() < 2) GTEST_SKIP() << "ezdxf 1.4 not in " << BuildDir() << "/venv (make test installs it)";
}

INSTANTIATE_TEST_SUITE_P(Versions, DxfReaders,
                         ::testing::ValuesIn(kCases),
                         [](const auto& info) {
                           return std::string(info.param.version == std::string("r12") ? "R12" : "R2000") + "_" +
                                  info.param.layers;
                         });

TEST(DxfCli, UnknownVersionOrLayersIsBadInput) {
  const std::string dir = glassgen_test::ScratchDir("dxf-bad");
  for (auto [flag, value] : {std::pair{"--dxf-version", "14"}, std::pair{"--dxf-layers", "colour"}}) {
    auto r = glassgen_test::Glassgen({"window", "--formats", "dxf", "--out", dir + "/o", flag, value}, {dir, 60});
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find(std::string("glassgen: ") + flag + ": "), std::string::npos) << r.err;
    EXPECT_FALSE(Exists(dir + "/o/Window.dxf"));
  }
  glassgen_test::RemoveTree(dir);
}

}  // namespace
