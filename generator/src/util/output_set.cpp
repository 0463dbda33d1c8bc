#include "util/output_set.h"

#include <atomic>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <mutex>
#include <sys/stat.h>
#include <unistd.h>

#include "util/error.h"

namespace glassgen {
namespace {

// Temp files alive in this process, for the signal handler. Fixed-size and
// lock-free to read, since a handler may run at any point.
constexpr int kMaxTemps = 256;
char g_temps[kMaxTemps][1024];
std::atomic<bool> g_used[kMaxTemps];
std::mutex g_mutex;

void OnSignal(int sig) {
  for (int k = 0; k < kMaxTemps; ++k)
    if (g_used[k].load()) unlink(g_temps[k]);
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

void InstallHandlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    std::signal(SIGINT, OnSignal);
    std::signal(SIGTERM, OnSignal);
  });
}

void Register(const std::string& path) {
  std::lock_guard<std::mutex> lock(g_mutex);
  for (int k = 0; k < kMaxTemps; ++k) {
    if (!g_used[k].load()) {
      std::snprintf(g_temps[k], sizeof g_temps[k], "%s", path.c_str());
      g_used[k].store(true);
      return;
    }
  }
}

void Unregister(const std::string& path) {
  std::lock_guard<std::mutex> lock(g_mutex);
  for (int k = 0; k < kMaxTemps; ++k)
    if (g_used[k].load() && path == g_temps[k]) g_used[k].store(false);
}

void MakeDirs(const std::string& dir) {
  std::string partial;
  for (size_t pos = 0; pos <= dir.size(); ++pos) {
    if (pos == dir.size() || dir[pos] == '/') {
      partial = dir.substr(0, pos);
      if (partial.empty()) continue;
      struct stat st;
      if (stat(partial.c_str(), &st) == 0) {
        if (!S_ISDIR(st.st_mode))
          throw OutputError("--out " + dir + ": " + partial + " exists and is not a directory");
      } else if (mkdir(partial.c_str(), 0777) != 0 && errno != EEXIST) {
        throw OutputError("--out " + dir + ": cannot create directory: " + std::strerror(errno));
      }
    }
  }
}

}  // namespace

OutputSet::OutputSet(const std::string& dir) : dir_(dir.empty() ? "." : dir) {
  InstallHandlers();
  MakeDirs(dir_);
  if (access(dir_.c_str(), W_OK | X_OK) != 0)
    throw OutputError("--out " + dir_ + ": directory is not writable");
}

OutputSet::~OutputSet() {
  if (committed_) return;
  for (auto& e : entries_) {
    unlink(e.temp.c_str());
    Unregister(e.temp);
  }
}

std::string OutputSet::FinalPath(const std::string& name) const { return dir_ + "/" + name; }

std::string OutputSet::Stage(const std::string& name) {
  // Keep the real extension last: OpenImageIO picks the format from it.
  std::string temp = dir_ + "/.glassgen-tmp-" + std::to_string(getpid()) + "-" +
                     std::to_string(entries_.size()) + "-" + name;
  Register(temp);
  entries_.push_back({temp, FinalPath(name)});
  return temp;
}

void OutputSet::WriteFile(const std::string& name, const std::string& bytes) {
  std::string temp = Stage(name);
  std::ofstream out(temp, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  out.close();
  if (!out) throw OutputError(FinalPath(name) + ": cannot write: " + std::strerror(errno));
}

void OutputSet::Commit() {
  for (auto& e : entries_) {
    if (std::rename(e.temp.c_str(), e.final_path.c_str()) != 0)
      throw OutputError(e.final_path + ": cannot rename into place: " + std::strerror(errno));
    Unregister(e.temp);
  }
  committed_ = true;
}

}  // namespace glassgen
