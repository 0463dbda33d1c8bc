// Files and folders for tests: read and write whole files, fresh scratch
// folders, and snapshots of a tree to prove that nothing changed.
#pragma once
#include <map>
#include <string>

namespace glassgen_test {

// The whole file as bytes ("" when it cannot be read).
std::string Slurp(const std::string& path);
// Writes `bytes` to `path` (truncating); false when it cannot.
bool WriteFile(const std::string& path, const std::string& bytes);
bool Exists(const std::string& path);
// Removes `path` and everything below it (read-only folders included).
void RemoveTree(const std::string& path);

// A fresh empty folder $TMPDIR/glassgen-TAG-XXXXXX (mkdtemp: unique across
// processes, so parallel ctest runs never share one), removed when the test
// program ends, or kept and named on stdout when any of its tests failed
// (or GLASSGEN_KEEP_SCRATCH=1 is set).
std::string ScratchDir(const std::string& tag);

// A scratch folder that removes itself at the end of the test, or is kept
// (and named on stdout) when the test failed, for inspection.
class Scratch {
 public:
  explicit Scratch(const std::string& tag) : path_(ScratchDir(tag)) {}
  ~Scratch();
  Scratch(const Scratch&) = delete;
  Scratch& operator=(const Scratch&) = delete;
  const std::string& path() const { return path_; }
  std::string operator/(const std::string& name) const { return path_ + "/" + name; }

 private:
  std::string path_;
};

// Path (relative to the root) -> bytes for files, "<dir>" for folders.
using Snapshot = std::map<std::string, std::string>;
Snapshot TakeSnapshot(const std::string& root);
// The differences, one line each ("new: x", "changed: x", "removed: x"); "" when equal.
std::string DiffSnapshots(const Snapshot& before, const Snapshot& after);

}  // namespace glassgen_test
