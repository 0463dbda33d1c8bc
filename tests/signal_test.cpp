// Interrupted runs leave no partial outputs: SIGINT or SIGTERM in
// the middle of a large job removes the temp files in the output folder and
// the folders the run created; files that were there stay byte-identical;
// finished outputs appear only by rename, all together at the end.
#include <gtest/gtest.h>

#include <dirent.h>
#include <signal.h>

#include <chrono>
#include <string>
#include <thread>
#include <vector>

#include "support/support.h"

namespace {

bool HasTempFile(const std::string& dir) {
  DIR* d = opendir(dir.c_str());
  if (!d) return false;
  bool found = false;
  while (dirent* e = readdir(d))
    if (std::string(e->d_name).rfind(".glassgen-tmp", 0) == 0) found = true;
  closedir(d);
  return found;
}

using glassgen_test::Exists;

// Still running? Does not reap it (WNOWAIT), so Wait gets the status.
bool Running(pid_t pid) {
  siginfo_t info{};
  if (waitid(P_PID, static_cast<id_t>(pid), &info, WEXITED | WNOHANG | WNOWAIT) != 0) return false;
  return info.si_pid == 0;
}

// The formats to write: every one the binary has, so every stage's temp
// files are in play.
std::string AllFormats() {
  std::string list;
  for (const std::string& f : glassgen_test::GlassgenFormats())
    if (f == "png" || f == "inc" || f == "json" || f == "svg" || f == "dxf" || f == "bom")
      list += (list.empty() ? "" : ",") + f;
  return list.empty() ? "json" : list;
}

std::string WindowHelp() {
  return glassgen_test::Glassgen({"window", "--help"}).out;
}

struct Outcome {
  bool saw_temp = false;
  glassgen_test::RunResult result;
};

// Starts a large job writing to `out`, waits until `ready(out)` holds, sends
// `sig`, and waits for the end.
template <class Ready>
Outcome InterruptWhen(const std::vector<std::string>& args, const std::string& cwd, int sig,
                      Ready ready) {
  Outcome o;
  auto child = glassgen_test::Spawn(glassgen_test::GlassgenArgv(args), {cwd});
  auto t0 = std::chrono::steady_clock::now();
  while (std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() < 240) {
    if (ready()) {
      o.saw_temp = true;
      kill(child.pid, sig);
      break;
    }
    if (!Running(child.pid)) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  o.result = glassgen_test::Wait(child, 240);
  return o;
}

class Interrupt : public ::testing::TestWithParam<int> {};

// The signal arrives while stages are writing: temp files exist.
TEST_P(Interrupt, WhileWritingLeavesOnlyTheUsersFiles) {
  const int sig = GetParam();
  const std::string d = glassgen_test::ScratchDir("sig");
  const std::string out = d + "/out";
  mkdir(out.c_str(), 0755);
  glassgen_test::WriteFile(out + "/Big.json", "{\"earlier\": true}\n");
  glassgen_test::WriteFile(out + "/Big.inc", "// earlier\n");
  glassgen_test::WriteFile(out + "/mine.txt", "the user's\n");
  const auto before = glassgen_test::TakeSnapshot(d);

  // ~54000 cells (under the 16-bit id layer's limit), large image layers.
  std::vector<std::string> args = {"window", "--name", "Big", "--size", "700x700", "--cell", "3", "--came", "0.5",
                                   "--heart", "0.2", "--formats", AllFormats(), "--out", out, "--threads", "2"};
  if (WindowHelp().find("--max-screen-px ") != std::string::npos) {
    args.push_back("--max-screen-px");
    args.push_back("1500");
  }
  Outcome o = InterruptWhen(args, d, sig, [&] { return HasTempFile(out); });
  ASSERT_TRUE(o.saw_temp) << "the job ended before any temp file appeared: " << o.result.err;
  EXPECT_EQ(o.result.signal, sig) << "exit " << o.result.code << ": " << o.result.err;
  EXPECT_EQ(glassgen_test::DiffSnapshots(before, glassgen_test::TakeSnapshot(d)), "");
  glassgen_test::RemoveTree(d);
}

// The signal arrives while the cells are computed, before any file: the
// output folders the run created are removed again.
TEST_P(Interrupt, WhileComputingRemovesCreatedFolders) {
  const int sig = GetParam();
  const std::string d = glassgen_test::ScratchDir("sig2");
  const std::string out = d + "/new/deeper/out";
  const auto before = glassgen_test::TakeSnapshot(d);
  std::vector<std::string> args = {"window", "--size", "1000x1000", "--cell", "1",  "--came", "0.5",
                                   "--heart", "0.2", "--out", out, "--threads", "2"};
  Outcome o = InterruptWhen(args, d, sig, [&] { return Exists(out); });
  ASSERT_TRUE(o.saw_temp) << "the output folder never appeared: " << o.result.err;
  EXPECT_EQ(o.result.signal, sig) << "exit " << o.result.code << ": " << o.result.err;
  EXPECT_EQ(glassgen_test::DiffSnapshots(before, glassgen_test::TakeSnapshot(d)), "");
  glassgen_test::RemoveTree(d);
}

INSTANTIATE_TEST_SUITE_P(Signals, Interrupt, ::testing::Values(SIGINT, SIGTERM),
                         [](const ::testing::TestParamInfo<int>& i) {
                           return std::string(i.param == SIGINT ? "SIGINT" : "SIGTERM");
                         });

// At any moment, a run is either complete (every output there, no temp) or
// never happened: signals at several points of one job.
TEST(Interrupt, AllOrNothingAtAnyMoment) {
  const std::string d = glassgen_test::ScratchDir("sig3");
  const std::string out = d + "/out";
  std::vector<std::string> args = {"window", "--size", "250x250", "--cell", "2.5", "--came", "0.5", "--heart", "0.2",
                                   "--formats", AllFormats(), "--out", out, "--threads", "2", "-q"};
  // The full set of outputs, from an uninterrupted run, and how long it takes.
  const auto t0 = std::chrono::steady_clock::now();
  auto full = glassgen_test::Glassgen(args, {d, 240});
  const double run_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_EQ(full.code, 0) << full.err;
  const auto complete = glassgen_test::TakeSnapshot(out);
  ASSERT_FALSE(complete.empty());
  int interrupted = 0;
  // Moments spread over the run as this machine times it (early: computing
  // cells; late: writing, renaming).
  for (double at : {0.05, 0.35, 0.75, 0.95}) {
    const int delay_ms = static_cast<int>(at * run_ms);
    glassgen_test::RemoveTree(out);
    auto child = glassgen_test::Spawn(glassgen_test::GlassgenArgv(args), {d});
    std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms));
    kill(child.pid, SIGTERM);
    auto r = glassgen_test::Wait(child, 240);
    auto now = glassgen_test::TakeSnapshot(d);
    now.erase("out");
    const auto got = glassgen_test::TakeSnapshot(out);
    if (r.signal == SIGTERM && !(Exists(out) && glassgen_test::DiffSnapshots(complete, got).empty())) {
      // Interrupted before the commit: nothing at all. (A signal during the
      // renames finishes them: then it counts as complete, below.)
      ++interrupted;
      EXPECT_FALSE(Exists(out)) << "after " << delay_ms << " ms: the run was interrupted but left its folder with "
                                << got.size() << " files";
      EXPECT_TRUE(now.empty()) << "after " << delay_ms << " ms: left " << now.begin()->first;
    } else if (r.signal == SIGTERM) {
      SUCCEED() << "signal during or after the commit: complete outputs";
    } else {
      EXPECT_EQ(r.code, 0) << r.err;
      EXPECT_EQ(glassgen_test::DiffSnapshots(complete, glassgen_test::TakeSnapshot(out)), "")
          << "after " << delay_ms << " ms: a finished run differs from the uninterrupted one";
    }
  }
  EXPECT_GT(interrupted, 0) << "no signal landed during the job; make it larger";
  glassgen_test::RemoveTree(d);
}

}  // namespace
