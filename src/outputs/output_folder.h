#pragma once
// A run's output folder, untouched until the run's inputs are known good: the scene
// (scene.xml, assets/) is built in a staging folder beside it, at the same depth so that
// scene.xml's relative include of the head model holds in both, and moved in by Open(). A
// start that fails before Open leaves the folder as it was: the staging folder, and any parent
// folder made for it, are removed. Open also removes an earlier run's outputs, so that every
// file in the folder belongs to one run.

#include <filesystem>
#include <string>
#include <vector>

namespace mexi {

/// Every name a run writes into its folder, final and temporary (run.log is batch's: kept).
const std::vector<std::string>& RunOutputNames();

class OutputFolder {
 public:
  /// Checks `dir` (not a file; writable where it exists) and makes the staging folder beside
  /// it. @throws InputError.
  explicit OutputFolder(const std::string& dir);
  ~OutputFolder();  // not opened: the staging folder and the parents made for it are removed
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;

  /// Where the scene is built before Open.
  const std::filesystem::path& staging() const { return staging_; }
  std::string dir() const { return dir_.string(); }
  bool opened() const { return opened_; }

  /// The inputs are good: the folder is made, cleared of an earlier run's outputs, and the
  /// staged scene moves in (each file flushed first). @throws WriteError.
  void Open();

 private:
  void Abandon();
  std::filesystem::path dir_, staging_, made_;  // made_: the topmost folder this start made
  bool opened_ = false;
};

}  // namespace mexi
