// The in-process entry point (app/cli.h) answers as a fresh process would,
// however often it is called and whatever came before: a refused argument
// list leaves nothing behind that changes the next run.
#include <gtest/gtest.h>

#include <unistd.h>

#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "app/cli.h"
#include "support/in_process.h"
#include "support/support.h"

namespace {

// The summary line's timings differ from run to run.
std::string WithoutTimes(const std::string& s) { return std::regex_replace(s, std::regex("[0-9]+\\.[0-9]+ s"), "T s"); }

const std::vector<std::string> kGood = {"window", "--out", "o", "--formats", "json,png,inc,svg,dxf,bom",
                                        "--size", "300x400", "--cell", "40", "--seed", "5", "--print", "a4"};

class Reentrant : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = glassgen_test::ScratchDir("reentrant");
    ASSERT_FALSE(dir_.empty());
  }
  void TearDown() override { glassgen_test::RemoveTree(dir_); }
  // A fresh empty folder under the test's.
  std::string Fresh(const std::string& name) {
    std::string d = dir_ + "/" + name;
    EXPECT_EQ(mkdir(d.c_str(), 0755), 0);
    return d;
  }
  std::string dir_;
};

TEST_F(Reentrant, BadThenGoodGivesWhatAFreshProcessGives) {
  const std::string bad_dir = Fresh("bad"), here = Fresh("here"), sub = Fresh("sub");
  std::vector<std::string> bad = kGood;
  bad.insert(bad.end(), {"--palette", "/nonexistent.pal"});
  glassgen_test::RunResult b = glassgen_test::RunInProcess(bad, bad_dir);
  EXPECT_EQ(b.code, 2);
  EXPECT_NE(b.err.find("glassgen: --palette: '/nonexistent.pal'"), std::string::npos) << b.err;
  EXPECT_EQ(glassgen_test::TakeSnapshot(bad_dir).size(), 0u) << "a refused run wrote files";

  glassgen_test::RunResult g = glassgen_test::RunInProcess(kGood, here);
  ASSERT_EQ(g.code, 0) << g.err;
  auto fresh = glassgen_test::Glassgen(kGood, {sub});
  ASSERT_EQ(fresh.code, 0) << fresh.err;
  EXPECT_EQ(g.err, fresh.err);
  EXPECT_EQ(WithoutTimes(g.out), WithoutTimes(fresh.out));
  const auto in_process = glassgen_test::TakeSnapshot(here), subprocess = glassgen_test::TakeSnapshot(sub);
  EXPECT_GE(in_process.size(), 10u);  // the folder, json, 4 png, inc, svg, dxf, csv, pages
  EXPECT_EQ(glassgen_test::DiffSnapshots(subprocess, in_process), "");
}

// Every stage's options are the call's: a run with other colours, image
// layers, came and pattern options changes nothing for the next one.
TEST_F(Reentrant, OptionsDoNotCarryOver) {
  const std::string first = Fresh("first"), other = Fresh("other"), again = Fresh("again");
  ASSERT_EQ(glassgen_test::RunInProcess(kGood, first).code, 0);
  std::vector<std::string> changed = kGood;
  changed.insert(changed.end(), {"--colors", "hash", "--palette", "pastel", "--glass-amount", "0", "--came-repr",
                                 "prism", "--fix-small", "merge", "--min-angle", "10", "--came-style", "painted"});
  ASSERT_EQ(glassgen_test::RunInProcess(changed, other).code, 0);
  ASSERT_EQ(glassgen_test::RunInProcess(kGood, again).code, 0);
  EXPECT_NE(glassgen_test::DiffSnapshots(glassgen_test::TakeSnapshot(first), glassgen_test::TakeSnapshot(other)), "");
  EXPECT_EQ(glassgen_test::DiffSnapshots(glassgen_test::TakeSnapshot(first), glassgen_test::TakeSnapshot(again)), "");
}

// DryRun (the options fuzzer's function) is a function of its arguments.
TEST(DryRun, SameAnswerWhateverRanBefore) {
  std::string m1, m2, m3;
  glassgen::WindowOptions o;
  EXPECT_EQ(glassgen::detail::DryRun({"window", "--size", "300x200"}, &m1, &o), 0) << m1;
  EXPECT_EQ(glassgen::detail::DryRun({"window", "--palette", "/nonexistent.pal"}, &m2), 2);
  EXPECT_EQ(glassgen::detail::DryRun({"window", "--came-repr", "nonsense"}, &m2), 2);
  EXPECT_EQ(glassgen::detail::DryRun({"window", "--size", "300x200"}, &m3, &o), 0) << m3;
  EXPECT_EQ(m1, "");
  EXPECT_EQ(m3, "");
  EXPECT_EQ(o.color.palette, "medieval");
  EXPECT_EQ(o.came.repr, glassgen::CameRepr::Mesh2);
}

}  // namespace
