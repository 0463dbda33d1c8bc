// The studio's tabs (sessions.h).
#include "sessions.h"

#include <filesystem>
#include <random>
#include <vector>

namespace glassgen::studio {
namespace {

// 128 random bits from the system's source: a tab's id is its only key.
std::string RandomId() {
  std::random_device rd;
  std::string id;
  for (int k = 0; k < 4; ++k) {
    char buf[9];
    std::snprintf(buf, sizeof buf, "%08x", static_cast<unsigned>(rd()));
    id += buf;
  }
  return id;
}

void Remove(const std::shared_ptr<Tab>& tab) {
  {
    std::lock_guard<std::mutex> lock(tab->mutex);
    tab->render.reset();  // kills POV-Ray and waits for it
  }
  std::error_code ec;
  std::filesystem::remove_all(tab->dir, ec);
}

}  // namespace

Tabs::~Tabs() {
  for (auto& [id, e] : tabs_) Remove(e.tab);
}

std::string Tabs::Open() {
  const std::string id = RandomId();
  auto tab = std::make_shared<Tab>();
  std::lock_guard<std::mutex> lock(mutex_);
  tab->dir = root_ + "/tab" + std::to_string(++next_);
  std::filesystem::create_directories(tab->dir);
  tabs_[id] = {tab, std::chrono::steady_clock::now()};
  return id;
}

std::shared_ptr<Tab> Tabs::Find(const std::string& id) {
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = tabs_.find(id);
  if (it == tabs_.end()) return nullptr;
  it->second.seen = std::chrono::steady_clock::now();
  return it->second.tab;
}

void Tabs::Close(const std::string& id) {
  std::shared_ptr<Tab> tab;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = tabs_.find(id);
    if (it == tabs_.end()) return;
    tab = it->second.tab;
    tabs_.erase(it);
  }
  Remove(tab);
}

void Tabs::DropIdle() {
  std::vector<std::shared_ptr<Tab>> gone;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto now = std::chrono::steady_clock::now();
    for (auto it = tabs_.begin(); it != tabs_.end();)
      // A handler holding the tab (a long window) keeps it.
      if (now - it->second.seen > kTabTimeout && it->second.tab.use_count() == 1) {
        gone.push_back(it->second.tab);
        it = tabs_.erase(it);
      } else {
        ++it;
      }
  }
  for (auto& t : gone) Remove(t);
}

size_t Tabs::size() {
  std::lock_guard<std::mutex> lock(mutex_);
  return tabs_.size();
}

}  // namespace glassgen::studio
