// Atomic output (OIIO style): every file is written to a hidden temp file in
// its destination folder and renamed into place only when the whole run has
// succeeded. On failure or on SIGINT/SIGTERM the temp files are removed, so
// no partial output appears and nothing of the user's is overwritten.
#pragma once
#include <functional>
#include <iosfwd>
#include <map>
#include <string>
#include <vector>

namespace glassgen {

// The files of one run by name, as bytes (OutputSet(FileBytes*)).
using FileBytes = std::map<std::string, std::string>;

class OutputSet {
 public:
  // `dir` is created if missing; throws OutputError naming it when it is a
  // file or cannot be written.
  explicit OutputSet(const std::string& dir);
  // Files kept in memory: Commit moves them into `files` instead of renaming
  // them into a folder. Writers that need a path (Stage) get one in a private
  // temp folder, removed with the set. For the studio's server, which runs
  // the same pipeline many times at once and never writes the user's folders.
  explicit OutputSet(FileBytes* files);
  ~OutputSet();  // removes temp files that were not committed
  OutputSet(const OutputSet&) = delete;
  OutputSet& operator=(const OutputSet&) = delete;

  // A fresh temp path to write `name` (a file name within the folder) to.
  std::string Stage(const std::string& name);
  // Writes bytes to a staged file for `name` in one call.
  void WriteFile(const std::string& name, const std::string& bytes);
  // Stages `name` and lets `write` stream its bytes (large files that need
  // not sit in memory whole).
  void WriteFileWith(const std::string& name, const std::function<void(std::ostream&)>& write);
  // Renames every staged file into place.
  void Commit();
  // Final path of `name`.
  std::string FinalPath(const std::string& name) const;
  const std::string& dir() const { return dir_; }

 private:
  struct Entry { std::string temp, final_path; };
  void CommitToMemory();
  std::string dir_;
  FileBytes* memory_ = nullptr;  // in memory: where Commit puts the files
  FileBytes written_;            // in memory: WriteFileWith's files until Commit
  std::vector<Entry> entries_;
  bool committed_ = false;
};

}  // namespace glassgen
