#include "util/output_set.h"

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <mutex>
#include <sstream>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "util/error.h"

namespace glassgen {
namespace {

// Temp files alive in this process, for the signal handler. Fixed-size and
// lock-free to read, since a handler may run at any point.
constexpr int kMaxTemps = 256;
constexpr size_t kMaxPath = 4096;
char g_temps[kMaxTemps][kMaxPath];
char g_finals[kMaxTemps][kMaxPath];
std::atomic<bool> g_used[kMaxTemps];
// Set while Commit renames: a signal then finishes the renames instead of
// removing the rest, so a run is all or nothing.
std::atomic<bool> g_committing{false};
// Directories this process created for --out, deepest last; removed (when
// still empty) if the run does not commit.
constexpr int kMaxDirs = 64;
char g_dirs[kMaxDirs][kMaxPath];
std::atomic<int> g_dir_count{0};
std::atomic<bool> g_committed{false};
std::mutex g_mutex;

void RemoveCreatedDirs() {
  for (int k = g_dir_count.load() - 1; k >= 0; --k) rmdir(g_dirs[k]);  // fails harmlessly when not empty
  g_dir_count.store(0);
}

// Only async-signal-safe calls: unlink, rename, rmdir, signal, raise.
void OnSignal(int sig) {
  const bool finish = g_committing.load();
  for (int k = 0; k < kMaxTemps; ++k) {
    if (!g_used[k].load()) continue;
    if (finish) rename(g_temps[k], g_finals[k]);
    else unlink(g_temps[k]);
  }
  if (!g_committed.load() && !finish) RemoveCreatedDirs();
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

void InstallHandlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    std::signal(SIGINT, OnSignal);
    std::signal(SIGTERM, OnSignal);
    std::signal(SIGHUP, OnSignal);
  });
}

void Register(const std::string& path, const std::string& final_path) {
  if (path.size() >= kMaxPath || final_path.size() >= kMaxPath)
    throw OutputError(path.substr(0, 64) + "...: path too long");
  std::lock_guard<std::mutex> lock(g_mutex);
  for (int k = 0; k < kMaxTemps; ++k) {
    if (!g_used[k].load()) {
      std::snprintf(g_temps[k], sizeof g_temps[k], "%s", path.c_str());
      std::snprintf(g_finals[k], sizeof g_finals[k], "%s", final_path.c_str());
      g_used[k].store(true);
      return;
    }
  }
  throw OutputError(path + ": more than 256 output files in one run");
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
      } else {
        // Registered before it exists: a signal between mkdir and the
        // registration would otherwise leave the folder behind (the
        // handler's rmdir of a folder not made yet fails harmlessly).
        std::lock_guard<std::mutex> lock(g_mutex);
        const int k = g_dir_count.load();
        const bool tracked = k < kMaxDirs && partial.size() < kMaxPath;
        if (tracked) {
          std::snprintf(g_dirs[k], sizeof g_dirs[k], "%s", partial.c_str());
          g_dir_count.store(k + 1);
        }
        if (mkdir(partial.c_str(), 0777) != 0) {
          const int err = errno;
          if (tracked) g_dir_count.store(k);  // not ours
          if (err != EEXIST)
            throw OutputError("--out " + dir + ": cannot create directory " + partial + ": " + std::strerror(err));
        }
      }
    }
  }
}

}  // namespace

OutputSet::OutputSet(const std::string& dir) : dir_(dir.empty() ? "." : dir) {
  if (dir_.size() >= kMaxPath - 256) throw OutputError("--out: path too long");
  InstallHandlers();
  g_committed.store(false);
  try {
    MakeDirs(dir_);
    // Probe by creating a file: access() says yes to root on read-only
    // file systems and pseudo-file systems.
    std::string probe = dir_ + "/.glassgen-tmp-" + std::to_string(getpid()) + "-probe";
    Register(probe, probe);  // a signal now removes it too
    int fd = open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0600);
    if (fd < 0) {
      int err = errno;
      Unregister(probe);
      throw OutputError("--out " + dir_ + ": directory is not writable: " + std::strerror(err));
    }
    close(fd);
    unlink(probe.c_str());
    Unregister(probe);
  } catch (...) {
    RemoveCreatedDirs();
    throw;
  }
}

OutputSet::OutputSet(FileBytes* files) : memory_(files) {
  InstallHandlers();
  const char* tmp = std::getenv("TMPDIR");
  std::string pattern = std::string(tmp && *tmp ? tmp : "/tmp") + "/glassgen-run-XXXXXX";
  if (pattern.size() >= kMaxPath - 256) throw OutputError("TMPDIR: path too long");
  if (!mkdtemp(pattern.data())) throw OutputError(pattern + ": cannot create a temp folder: " + std::strerror(errno));
  dir_ = pattern;
}

OutputSet::~OutputSet() {
  if (!committed_)
    for (auto& e : entries_) {
      unlink(e.temp.c_str());
      Unregister(e.temp);
    }
  if (memory_) rmdir(dir_.c_str());
  else if (!committed_) RemoveCreatedDirs();
}

std::string OutputSet::FinalPath(const std::string& name) const { return dir_ + "/" + name; }

std::string OutputSet::Stage(const std::string& name) {
  // Keep the real extension last: OpenImageIO picks the format from it.
  std::string temp = dir_ + "/.glassgen-tmp-" + std::to_string(getpid()) + "-" +
                     std::to_string(entries_.size()) + "-" + name;
  Register(temp, FinalPath(name));
  entries_.push_back({temp, FinalPath(name)});
  return temp;
}

void OutputSet::WriteFile(const std::string& name, const std::string& bytes) {
  WriteFileWith(name, [&](std::ostream& out) { out.write(bytes.data(), static_cast<std::streamsize>(bytes.size())); });
}

void OutputSet::WriteFileWith(const std::string& name, const std::function<void(std::ostream&)>& write) {
  if (memory_) {
    std::ostringstream out;
    write(out);
    written_[name] = std::move(out).str();
    return;
  }
  std::string temp = Stage(name);
  std::ofstream out(temp, std::ios::binary | std::ios::trunc);
  write(out);
  out.close();
  if (!out) throw OutputError(FinalPath(name) + ": cannot write: " + std::strerror(errno));
}

// Staged files are read back and removed; written ones are moved over.
void OutputSet::CommitToMemory() {
  for (auto& e : entries_) {
    std::ifstream in(e.temp, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (!in.good() && !in.eof()) throw OutputError(e.final_path + ": cannot read back: " + std::strerror(errno));
    written_[e.final_path.substr(dir_.size() + 1)] = std::move(bytes);
    unlink(e.temp.c_str());
    Unregister(e.temp);
  }
  for (auto& f : written_) (*memory_)[f.first] = std::move(f.second);
  written_.clear();
  committed_ = true;
}

void OutputSet::Commit() {
  if (memory_) return CommitToMemory();
  g_committing.store(true);
  for (auto& e : entries_) {
    if (std::rename(e.temp.c_str(), e.final_path.c_str()) != 0) {
      g_committing.store(false);
      throw OutputError(e.final_path + ": cannot rename into place: " + std::strerror(errno));
    }
    Unregister(e.temp);
  }
  g_committing.store(false);
  committed_ = true;
  g_committed.store(true);
  std::lock_guard<std::mutex> lock(g_mutex);
  g_dir_count.store(0);  // they hold the outputs now
}

}  // namespace glassgen
