// Every fuzz input worth keeping runs in the ordinary suite: the committed
// seed corpus (generator/fuzz/corpus/TARGET/) and what fuzz runs found
// (generator/fuzz/regressions/TARGET/, named after what they caught), through
// the same checks the libFuzzer targets make (generator/fuzz/fuzz_checks.h).
#include <gtest/gtest.h>

#include <dirent.h>

#include <algorithm>
#include <map>
#include <string>
#include <vector>

#include "../generator/fuzz/fuzz_checks.h"
#include "support/support.h"

namespace {

std::vector<std::string> FilesIn(const std::string& dir) {
  std::vector<std::string> files;
  if (DIR* d = opendir(dir.c_str())) {
    while (dirent* e = readdir(d)) {
      std::string n = e->d_name;
      if (n != "." && n != ".." && n != "README.md") files.push_back(dir + "/" + n);
    }
    closedir(d);
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::string Bytes(const std::string& path) { return glassgen_test::Slurp(path); }

using Check = std::string (*)(const uint8_t*, size_t);

std::vector<std::string> Inputs(const std::string& target) {
  std::vector<std::string> files;
  for (const char* kind : {"corpus", "regressions"})
    for (const auto& f : FilesIn(std::string(GLASSGEN_SOURCE_DIR) + "/generator/fuzz/" + kind + "/" + target))
      files.push_back(f);
  return files;
}

size_t RunAll(const std::string& target, Check check) {
  size_t count = 0;
  for (const auto& f : Inputs(target)) {
    std::string b = Bytes(f);
    EXPECT_EQ(check(reinterpret_cast<const uint8_t*>(b.data()), b.size()), "") << f;
    ++count;
  }
  return count;
}

TEST(FuzzRegression, Options) { EXPECT_GE(RunAll("options", glassgen::fuzz::CheckOptions), 10u); }

// The options inputs run in one process: DryRun's answer to each (exit code
// and messages) must not depend on the inputs run before it, so the corpus
// runs forwards and backwards with the same answers.
std::map<std::string, std::string> DryRunAnswers(const std::vector<std::string>& files) {
  std::map<std::string, std::string> answers;
  for (const auto& f : files) {
    std::string b = Bytes(f);
    std::vector<std::string> args;
    if (!glassgen::fuzz::OptionArgs(reinterpret_cast<const uint8_t*>(b.data()), b.size(), args)) continue;
    std::string messages;
    const int code = glassgen::detail::DryRun(args, &messages);
    answers[f] = std::to_string(code) + " " + messages;
  }
  return answers;
}

TEST(FuzzRegression, OptionsAnswersDoNotDependOnOrder) {
  std::vector<std::string> files = Inputs("options");
  const auto forwards = DryRunAnswers(files);
  std::reverse(files.begin(), files.end());
  const auto backwards = DryRunAnswers(files);
  EXPECT_GE(forwards.size(), 10u);
  for (const auto& [f, answer] : forwards) EXPECT_EQ(backwards.at(f), answer) << f;
}

TEST(FuzzRegression, Palette) { EXPECT_GE(RunAll("palette", glassgen::fuzz::CheckPalette), 5u); }
TEST(FuzzRegression, Layout) { EXPECT_GE(RunAll("layout", glassgen::fuzz::CheckLayout), 5u); }
TEST(FuzzRegression, Cells) { EXPECT_GE(RunAll("cells", glassgen::fuzz::CheckCells), 10u); }

// The checks are not vacuous: inputs that must be refused are, and a
// window that must compute does.
TEST(FuzzChecks, CatchBrokenInvariants) {
  std::string messages;
  glassgen::WindowOptions o;
  EXPECT_EQ(glassgen::detail::DryRun({"window", "--size", "-1x5"}, &messages, &o), 2);
  EXPECT_EQ(messages, "glassgen: --size: must be positive (got -1)\n");
  messages.clear();
  EXPECT_EQ(glassgen::detail::DryRun({"window", "--size", "300x200", "--jitter", "0.5"}, &messages, &o), 0) << messages;
  EXPECT_EQ(o.core.width, 300);
  EXPECT_EQ(o.core.jitter, 0.5);
  // A rect window of 4 x 3 cells at jitter 0 has 12 cells.
  glassgen::Lattice l;
  l.cell_w = l.cell_h = 50, l.jitter = 0;
  auto layout = glassgen::ComputeCells(glassgen::MakeOutline(glassgen::OutlineKind::Rect, 200, 150, 0.1), l);
  EXPECT_EQ(layout.subdivision.sites.size(), 12u);
}

}  // namespace
