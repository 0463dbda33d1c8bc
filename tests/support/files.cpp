#include "support/files.h"

#include <dirent.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <mutex>
#include <sstream>
#include <vector>

#include <gtest/gtest.h>

namespace glassgen_test {

std::string Slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

bool WriteFile(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << bytes;
  return static_cast<bool>(out);
}

bool Exists(const std::string& path) {
  struct stat st;
  return lstat(path.c_str(), &st) == 0;
}

void RemoveTree(const std::string& path) {
  struct stat st;
  if (path.empty() || lstat(path.c_str(), &st) != 0) return;
  if (!S_ISDIR(st.st_mode)) {
    unlink(path.c_str());
    return;
  }
  chmod(path.c_str(), 0700);
  if (DIR* d = opendir(path.c_str())) {
    while (dirent* e = readdir(d)) {
      std::string n = e->d_name;
      if (n != "." && n != "..") RemoveTree(path + "/" + n);
    }
    closedir(d);
  }
  rmdir(path.c_str());
}

namespace {
// Every ScratchDir of this process, removed at exit (kept and named when any
// test failed): a folder may be shared by the tests of a suite or a
// function-local static, so none goes before the program's end. An atexit
// handler rather than a gtest listener: with a listener appended mid-run,
// LeakSanitizer's exit check crashed ("Tracer caught signal 11") in every
// ASan run of image_support_test.
struct ScratchRegistry {
  std::mutex mu;
  std::vector<std::string> paths;
};

ScratchRegistry& Registry() {
  static ScratchRegistry registry;
  static const bool registered = [] {
    // Runs before `registry` is destroyed (atexit order is the reverse of registration)
    // and while gtest's UnitTest still exists (it was constructed before any test ran).
    std::atexit([] {
      ScratchRegistry& r = Registry();
      std::lock_guard<std::mutex> lock(r.mu);
      const char* keep = std::getenv("GLASSGEN_KEEP_SCRATCH");
      const bool failed = ::testing::UnitTest::GetInstance()->Failed();
      for (const std::string& p : r.paths) {
        if (failed || (keep && *keep))
          std::printf("kept %s for inspection\n", p.c_str());
        else
          RemoveTree(p);
      }
      r.paths.clear();
    });
    return true;
  }();
  (void)registered;
  return registry;
}
}  // namespace

std::string ScratchDir(const std::string& tag) {
  const char* base = std::getenv("TMPDIR");
  std::string templ = std::string(base && *base ? base : "/tmp") + "/glassgen-" + tag + "-XXXXXX";
  std::vector<char> buf(templ.begin(), templ.end());
  buf.push_back('\0');
  if (!mkdtemp(buf.data())) {
    ADD_FAILURE() << templ << ": mkdtemp failed";
    return "";
  }
  {
    ScratchRegistry& r = Registry();
    std::lock_guard<std::mutex> lock(r.mu);
    r.paths.push_back(buf.data());
  }
  return buf.data();
}

Scratch::~Scratch() {
  if (::testing::Test::HasFailure()) {
    std::printf("kept %s for inspection\n", path_.c_str());
    return;
  }
  RemoveTree(path_);
}

namespace {
void SnapshotInto(const std::string& root, const std::string& rel, Snapshot& snap) {
  DIR* d = opendir((rel.empty() ? root : root + "/" + rel).c_str());
  if (!d) return;
  while (dirent* e = readdir(d)) {
    std::string n = e->d_name;
    if (n == "." || n == "..") continue;
    std::string r = rel.empty() ? n : rel + "/" + n;
    struct stat st;
    if (lstat((root + "/" + r).c_str(), &st) != 0) continue;
    if (S_ISDIR(st.st_mode)) {
      snap[r] = "<dir>";
      SnapshotInto(root, r, snap);
    } else {
      snap[r] = Slurp(root + "/" + r);
    }
  }
  closedir(d);
}
}  // namespace

Snapshot TakeSnapshot(const std::string& root) {
  Snapshot s;
  SnapshotInto(root, "", s);
  return s;
}

std::string DiffSnapshots(const Snapshot& before, const Snapshot& after) {
  std::string d;
  for (const auto& [k, v] : after) {
    auto it = before.find(k);
    if (it == before.end()) d += "new: " + k + "\n";
    else if (it->second != v) d += "changed: " + k + "\n";
  }
  for (const auto& [k, v] : before)
    if (!after.count(k)) d += "removed: " + k + "\n";
  return d;
}

}  // namespace glassgen_test
