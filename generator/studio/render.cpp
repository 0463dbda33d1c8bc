// A tab's render (render.h).
#include "render.h"

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <iterator>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

namespace glassgen::studio {
namespace {

std::string ReadAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// "Rendered 1024 of 30000 pixels (3%)" -> 1024 / 30000.
bool ParseProgress(const std::string& line, double* fraction) {
  long done = 0, total = 0;
  const size_t at = line.rfind("Rendered ");
  if (at == std::string::npos || std::sscanf(line.c_str() + at, "Rendered %ld of %ld pixels", &done, &total) != 2 ||
      total <= 0)
    return false;
  *fraction = static_cast<double>(done) / static_cast<double>(total);
  return true;
}

// The child: its own process group (Cancel kills it whole), killed with the
// server, output to `out_fd`. Only async-signal-safe calls between fork and
// exec (the server has other threads): everything is prepared before.
[[noreturn]] void ExecPovray(const char* dir, char* const* argv, int out_fd) {
  setpgid(0, 0);
  prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (chdir(dir) != 0) _exit(127);
  dup2(out_fd, 1);
  dup2(out_fd, 2);
  close(out_fd);
  execvp("povray", argv);
  _exit(127);
}

}  // namespace

RenderJob::RenderJob(std::string dir) : dir_(std::move(dir)) {
  status_.state = "running";
  thread_ = std::thread([this] { Run(); });
}

RenderJob::~RenderJob() {
  Cancel();
  if (thread_.joinable()) thread_.join();
}

void RenderJob::Cancel() {
  cancelled_.store(true);
  std::lock_guard<std::mutex> lock(mutex_);
  if (child_ > 0) kill(-child_, SIGKILL);
}

RenderStatus RenderJob::Status() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return status_;
}

std::string RenderJob::Picture() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return picture_;
}

void RenderJob::Set(const std::function<void(RenderStatus&)>& change) {
  std::lock_guard<std::mutex> lock(mutex_);
  change(status_);
}

void RenderJob::Run() {
  // Draft: 320x240 without antialiasing, seconds; preview: 640x480 antialiased.
  const bool ok = RenderStage("draft", 320, 240) && RenderStage("preview", 640, 480);
  Set([&](RenderStatus& s) {
    if (cancelled_.load()) s.state = "cancelled";
    else if (ok) s.state = "done", s.progress = 1;
    else s.state = "failed";
  });
}

bool RenderJob::RenderStage(const std::string& stage, int width, int height) {
  if (cancelled_.load()) return false;
  Set([&](RenderStatus& s) { s.stage = stage, s.progress = 0; });
  int fds[2];
  if (pipe2(fds, O_CLOEXEC) != 0) {
    Set([&](RenderStatus& s) { s.message = std::string("render: cannot make a pipe: ") + std::strerror(errno); });
    return false;
  }
  const std::string out = stage + ".png";
  const std::vector<std::string> args = {"povray", stage + ".ini", "+Istudio.pov", "+O" + out,
                                         "+W" + std::to_string(width), "+H" + std::to_string(height), "+L.", "-D",
                                         "+WT2"};
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = 0;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (cancelled_.load()) {
      close(fds[0]), close(fds[1]);
      return false;
    }
    pid = fork();
    if (pid == 0) ExecPovray(dir_.c_str(), argv.data(), fds[1]);
    child_ = pid;
  }
  close(fds[1]);
  if (pid < 0) {
    close(fds[0]);
    Set([&](RenderStatus& s) { s.message = "render: cannot start povray"; });
    return false;
  }
  // POV-Ray ends its progress lines with CR; the last error line is kept.
  std::string line, last_error;
  char buf[4096];
  for (ssize_t n; (n = read(fds[0], buf, sizeof buf)) > 0;)
    for (ssize_t k = 0; k < n; ++k) {
      if (buf[k] != '\r' && buf[k] != '\n') {
        if (line.size() < 1000) line += buf[k];
        continue;
      }
      double f = 0;
      if (ParseProgress(line, &f)) Set([&](RenderStatus& s) { s.progress = f; });
      if (line.find("Parse Error") != std::string::npos || line.find("Error:") != std::string::npos ||
          (!last_error.empty() && last_error.back() == ':'))
        last_error = line;
      line.clear();
    }
  close(fds[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    child_ = 0;
  }
  if (cancelled_.load()) return false;
  std::string png = ReadAll(dir_ + "/" + out);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || png.empty()) {
    Set([&](RenderStatus& s) { s.message = "render: POV-Ray failed" + (last_error.empty() ? "" : ": " + last_error); });
    return false;
  }
  std::lock_guard<std::mutex> lock(mutex_);
  picture_ = std::move(png);
  status_.pictures += 1;
  status_.progress = 1;
  return true;
}

}  // namespace glassgen::studio
