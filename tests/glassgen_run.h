// Test helpers shared by the black-box tests (bad input, determinism,
// signals): run the real glassgen binary (GLASSGEN_BIN) in a given working
// directory with a timeout, capture stdout/stderr, and snapshot a directory
// tree (every file, hidden ones included, with its bytes) to compare later.
#pragma once
#include <dirent.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace glassgen_test {

struct RunResult {
  int exit_code = -1;   // -1 when killed by a signal
  int signal = 0;       // the signal that ended it, or 0
  bool timed_out = false;
  std::string out, err;
};

inline std::string ReadAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline void WriteAll(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << bytes;
}

// A fresh empty directory under $TMPDIR (or /tmp).
inline std::string MakeTempDir(const std::string& tag) {
  const char* base = std::getenv("TMPDIR");
  std::string templ = std::string(base && *base ? base : "/tmp") + "/glassgen-" + tag + "-XXXXXX";
  std::vector<char> buf(templ.begin(), templ.end());
  buf.push_back('\0');
  if (!mkdtemp(buf.data())) return "";
  return buf.data();
}

inline void RemoveTree(const std::string& path) {
  struct stat st;
  if (lstat(path.c_str(), &st) != 0) return;
  if (S_ISDIR(st.st_mode)) {
    chmod(path.c_str(), 0700);
    if (DIR* d = opendir(path.c_str())) {
      while (dirent* e = readdir(d)) {
        std::string n = e->d_name;
        if (n != "." && n != "..") RemoveTree(path + "/" + n);
      }
      closedir(d);
    }
    rmdir(path.c_str());
  } else {
    unlink(path.c_str());
  }
}

// Path (relative to root) -> bytes for files, "<dir>" for directories.
using Snapshot = std::map<std::string, std::string>;

inline void SnapshotInto(const std::string& root, const std::string& rel, Snapshot& snap) {
  std::string path = rel.empty() ? root : root + "/" + rel;
  DIR* d = opendir(path.c_str());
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
      snap[r] = ReadAll(root + "/" + r);
    }
  }
  closedir(d);
}

inline Snapshot TakeSnapshot(const std::string& root) {
  Snapshot s;
  SnapshotInto(root, "", s);
  return s;
}

// Differences between two snapshots, one line each ("" when equal).
inline std::string DiffSnapshots(const Snapshot& before, const Snapshot& after) {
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

// Starts GLASSGEN_BIN with `args` in `cwd`; stdout and stderr go to files in
// `capture_dir` (kept outside any directory a test snapshots).
inline pid_t Spawn(const std::vector<std::string>& args, const std::string& cwd, const std::string& capture_dir) {
  pid_t pid = fork();
  if (pid != 0) return pid;
  // Child.
  if (!cwd.empty() && chdir(cwd.c_str()) != 0) _exit(127);
  int o = open((capture_dir + "/stdout").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  int e = open((capture_dir + "/stderr").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  int n = open("/dev/null", O_RDONLY);
  if (o < 0 || e < 0 || n < 0) _exit(127);
  dup2(n, 0), dup2(o, 1), dup2(e, 2);
  setpgid(0, 0);
  std::vector<char*> argv;
  std::string bin = GLASSGEN_BIN;
  argv.push_back(const_cast<char*>(bin.c_str()));
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  execv(bin.c_str(), argv.data());
  _exit(127);
}

// Waits for pid, killing it after `timeout_s`.
inline RunResult Wait(pid_t pid, const std::string& capture_dir, double timeout_s) {
  RunResult r;
  auto t0 = std::chrono::steady_clock::now();
  int status = 0;
  for (;;) {
    pid_t w = waitpid(pid, &status, WNOHANG);
    if (w == pid) break;
    if (std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() > timeout_s) {
      kill(pid, SIGKILL);
      waitpid(pid, &status, 0);
      r.timed_out = true;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  if (WIFEXITED(status)) r.exit_code = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) r.signal = WTERMSIG(status);
  r.out = ReadAll(capture_dir + "/stdout");
  r.err = ReadAll(capture_dir + "/stderr");
  return r;
}

inline RunResult Run(const std::vector<std::string>& args, const std::string& cwd, const std::string& capture_dir,
                     double timeout_s = 60) {
  return Wait(Spawn(args, cwd, capture_dir), capture_dir, timeout_s);
}

inline std::string Join(const std::vector<std::string>& args) {
  std::string s = "glassgen";
  for (const auto& a : args) s += " '" + a + "'";
  return s;
}

}  // namespace glassgen_test
