// `glassgen window` + `glassgen verify` end to end on the hard cases, and
// verify's ability to catch a wrong layout (it must be able to fail).
#include <gtest/gtest.h>

#include <functional>
#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "support/hard_cases.h"
#include "support/support.h"

namespace {

using glassgen_test::Scratch;

// `cmd` through the shell; its stdout and stderr into *out.
int RunCmd(const std::string& cmd, std::string* out = nullptr) {
  auto r = glassgen_test::Shell(cmd);
  if (out) *out = r.out;
  return r.code;
}

using Case = glassgen_test::HardCase;

class VerifyCli : public ::testing::TestWithParam<Case> {};

TEST_P(VerifyCli, WindowThenVerifyAgrees) {
  const Case& c = GetParam();
  Scratch scratch("verify");
  const std::string dir = scratch.path();
  std::string out;
  ASSERT_EQ(RunCmd(std::string(GLASSGEN_BIN) + " window -q --came 0 --name T --out " + dir + " " + c.Args(), &out), 0) << c.name << ": " << out;
  EXPECT_EQ(RunCmd(std::string(GLASSGEN_BIN) + " verify " + dir + "/T.json", &out), 0) << c.name << ": " << out;
  EXPECT_NE(out.find("0 neighbour-set mismatches"), std::string::npos) << out;
}

INSTANTIATE_TEST_SUITE_P(HardCases, VerifyCli, ::testing::ValuesIn(glassgen_test::kHardCases),
                         [](const auto& info) { return glassgen_test::HardCaseTestName(info.param); });

// Rewrites T.json with `edit` applied, then expects verify to exit 1.
void ExpectVerifyCatches(const std::function<void(nlohmann::json&)>& edit, const char* what) {
  Scratch scratch("verify");
  const std::string dir = scratch.path();
  std::string out;
  ASSERT_EQ(RunCmd(std::string(GLASSGEN_BIN) + " window -q --name T --size 300x300 --cell 30 --out " + dir), 0);
  nlohmann::json j;
  {
    std::ifstream in(dir + "/T.json");
    in >> j;
  }
  edit(j);
  {
    std::ofstream o(dir + "/T.json");
    o << j.dump();
  }
  EXPECT_EQ(RunCmd(std::string(GLASSGEN_BIN) + " verify " + dir + "/T.json", &out), 1) << what << ": " << out;
  EXPECT_NE(out.find("disagrees with CGAL"), std::string::npos) << out;
}

TEST(VerifyCli, CatchesAMovedVertex) {
  // The shared vertex moves in the table and in every polygon that uses it.
  ExpectVerifyCatches([](nlohmann::json& j) {
    const int id = j["cells"][5]["ring"][0].get<int>();
    auto& v = j["vertices"][static_cast<size_t>(id)];
    v[0] = v[0].get<double>() + 1e-6;  // 3e-8 lattice units: above the 1e-9 tolerance
    for (auto& c : j["cells"])
      for (size_t k = 0; k < c["ring"].size(); ++k)
        if (c["ring"][k].get<int>() == id) c["polygon"][k] = v;
  }, "moved vertex");
}

TEST(VerifyCli, CatchesAMissingNeighbour) {
  // Cell 7 forgets a neighbour (in both its neighbour lists); that cell still names 7.
  ExpectVerifyCatches([](nlohmann::json& j) {
    auto& c = j["cells"][7];
    const int gone = c["neighbors"][0].get<int>();
    c["neighbors"].erase(0);
    for (auto& e : c["edge_neighbors"])
      if (e.get<int>() == gone) e = -1;
  }, "missing neighbour");
}

TEST(VerifyCli, RefusesNeighboursThatDisagreeWithEdges) {
  Scratch scratch("verify");
  const std::string dir = scratch.path();
  std::string out;
  ASSERT_EQ(RunCmd(std::string(GLASSGEN_BIN) + " window -q --name T --size 300x300 --cell 30 --out " + dir), 0);
  nlohmann::json j;
  {
    std::ifstream in(dir + "/T.json");
    in >> j;
  }
  j["cells"][7]["neighbors"].erase(0);
  {
    std::ofstream o(dir + "/T.json");
    o << j.dump();
  }
  EXPECT_EQ(RunCmd(std::string(GLASSGEN_BIN) + " verify " + dir + "/T.json", &out), 2) << out;
  EXPECT_NE(out.find("disagrees with \"edge_neighbors\""), std::string::npos) << out;
}

TEST(VerifyCli, CatchesADroppedCell) {
  // Drop the last cell and every reference to it: a well-formed layout that
  // is missing a cell.
  ExpectVerifyCatches([](nlohmann::json& j) {
    auto& cells = j["cells"];
    const int last = static_cast<int>(cells.size()) - 1;
    cells.erase(static_cast<size_t>(last));
    for (auto& c : cells) {
      std::vector<int> nb;
      for (int n : c["neighbors"]) if (n != last) nb.push_back(n);
      c["neighbors"] = nb;
      for (auto& e : c["edge_neighbors"]) if (e.get<int>() == last) e = -1;
    }
  }, "dropped cell");
}

TEST(VerifyCli, CatchesADifferentSeed) {
  ExpectVerifyCatches([](nlohmann::json& j) { j["lattice"]["seed"] = 2; }, "other seed");
}

}  // namespace
