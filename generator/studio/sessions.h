// The studio's tabs: each has a random id, a folder of the server's own (its
// photo, its renders) and at most one render. A tab the server has not heard
// from for kTabTimeout, and with no request under way, is gone: its render
// is killed and its folder removed. (The page pings every 5 s and says
// goodbye when it closes; the timeout is for tabs that could not.)
#pragma once
#include <atomic>
#include <chrono>
#include <map>
#include <memory>
#include <mutex>
#include <string>

#include "render.h"

namespace glassgen::studio {

constexpr std::chrono::seconds kTabTimeout{30};

struct Tab {
  std::string dir;         // the server's folder for this tab
  std::string photo_path;  // "" until a photo is uploaded
  std::unique_ptr<RenderJob> render;
  int renders = 0;
  std::mutex mutex;  // photo_path, render
  // Patterns run one at a time per tab; one that waited while a newer one
  // arrived is skipped (a slider's burst of designs costs two runs, not ten).
  std::mutex pattern_mutex;
  std::atomic<unsigned long long> patterns{0};
};

class Tabs {
 public:
  explicit Tabs(std::string root) : root_(std::move(root)) {}
  ~Tabs();
  std::string Open();                          // a new tab's id
  std::shared_ptr<Tab> Find(const std::string& id);  // nullptr when unknown or gone; marks it seen
  void Close(const std::string& id);
  void DropIdle();                             // tabs not seen for kTabTimeout
  size_t size();

 private:
  struct Entry {
    std::shared_ptr<Tab> tab;
    std::chrono::steady_clock::time_point seen;
  };
  std::string root_;
  std::mutex mutex_;
  std::map<std::string, Entry> tabs_;
  unsigned long long next_ = 0;
};

}  // namespace glassgen::studio
