// A tab's render: POV-Ray on the window in the studio's backlit scene,
// draft quality first, then preview, in a folder of the server's own.
//
// The job runs POV-Ray as a child process in its own process group; Cancel
// (the page's button, a new render, or the tab gone) kills the group. The
// latest finished picture stays readable while the next quality renders.
#pragma once
#include <atomic>
#include <functional>
#include <mutex>
#include <string>
#include <sys/types.h>
#include <thread>

namespace glassgen::studio {

struct RenderStatus {
  std::string state = "idle";  // idle | running | done | failed | cancelled
  std::string stage;           // draft | preview
  double progress = 0;         // of the current stage, 0..1
  int pictures = 0;            // pictures finished so far (the page reloads on a change)
  std::string message;         // failed: POV-Ray's error line
};

class RenderJob {
 public:
  // `dir` holds Pane.inc and its maps, studio.pov and the library includes.
  explicit RenderJob(std::string dir);
  ~RenderJob();  // cancels and waits
  RenderJob(const RenderJob&) = delete;
  RenderJob& operator=(const RenderJob&) = delete;

  void Cancel();
  RenderStatus Status() const;
  std::string Picture() const;  // the latest finished PNG, "" before the first

 private:
  void Run();
  bool RenderStage(const std::string& stage, int width, int height);
  void Set(const std::function<void(RenderStatus&)>& change);

  std::string dir_;
  mutable std::mutex mutex_;
  RenderStatus status_;
  std::string picture_;
  std::atomic<bool> cancelled_{false};
  pid_t child_ = 0;  // under mutex_
  std::thread thread_;
};

}  // namespace glassgen::studio
