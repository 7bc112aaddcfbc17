#pragma once
// A writer's output folder, whole at every moment (docs/outputs.md, "What a reader can rely
// on"). Everything is written into a staging folder beside it (the same parent: the same file
// system, and the same depth, so that scene.xml's relative include of the head model holds in
// both); when the writer ends, the staging folder is swapped into place in one step (renameat2
// with RENAME_EXCHANGE; where the file system cannot, the old folder is renamed aside and the
// new one in). A reader sees the old folder or the new one, never a mix, and a process killed at
// any moment leaves the old folder untouched beside a staging folder, which the next writer into
// the folder removes. A lock beside the folder (flock, as git's index.lock) refuses a second
// writer at once.
//
// A start that fails before Open leaves the folder as it was: the staging folder, and any parent
// folder made for it, are removed.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace mexi {

/// The entries a writer owns in its folder: an earlier run's are dropped at the swap; every other
/// entry (a batch's run.log, the user's own files) is carried into the new folder.
struct OwnedNames {
  std::vector<std::string> names;     // exactly these
  std::vector<std::string> suffixes;  // and any name that ends so ("_annotated.png")
  bool Owns(const std::string& name) const;
};

/// Every name a run writes into its folder, final and temporary (run.log is batch's: kept).
const OwnedNames& RunOutputNames();

/// Who may hold a folder's lock: one writer (kExclusive), or writers that each own other entries
/// of it (kShared: the shards of a batch, which share their folder), which keep out exclusive ones.
enum class LockKind : std::uint8_t { kExclusive, kShared };

/// The lock on a folder: `<parent>/.<name>.lock`, held with flock, which the kernel drops with
/// the process (a dead holder's lock is no lock). The file holds each holder's PID and command
/// line, for the one-line message a refused writer gets.
class FolderLock {
 public:
  /// Takes the lock at once or not at all; the folder's parent must exist. @throws InputError
  /// naming the holder ("in use by pid N (mexi run ...)") or why the lock file cannot be made.
  FolderLock(const std::filesystem::path& dir, LockKind kind);
  ~FolderLock();  // the last holder removes the lock file
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
  LockKind kind_;
  int fd_ = -1;
};

/// How the staging folder takes the folder's place: exchanged in one step (renameat2
/// RENAME_EXCHANGE), or, where the file system cannot, the old folder renamed to `aside` first.
enum class SwapMethod : std::uint8_t { kExchange, kAside };

/// Puts `staging` in the place of `dir` (kExchange falls back to kAside where the file system
/// refuses it). Returns where the old folder is now (`staging` or `aside`), or an empty path when
/// there was none. @throws WriteError; `dir` and `staging` are as they were then.
std::filesystem::path SwapFolders(const std::filesystem::path& staging, const std::filesystem::path& dir,
                                  const std::filesystem::path& aside, SwapMethod method);

/// What a folder opened for writing does when it is dropped without Commit (an exception on the
/// way out): a run's is swapped in, since its summary says how the run ended; a gallery's is
/// discarded, and the old folder stays.
enum class Unfinished : std::uint8_t { kSwapIn, kDiscard };

class OutputFolder {
 public:
  /// Checks `dir` (not a file; writable where it exists, and its parent), takes its lock,
  /// removes what killed writers left beside it (saying so) and makes the staging folder.
  /// @throws InputError (another writer holds the folder: exit 2 at the CLI).
  OutputFolder(const std::string& dir, OwnedNames owned, Unfinished unfinished = Unfinished::kSwapIn);
  ~OutputFolder();  // see Unfinished; not opened: the staging folder and the parents made are removed
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;

  /// Where everything is written; the files a writer does not own are linked in (Open, Commit).
  const std::filesystem::path& staging() const { return staging_; }
  /// The folder as given (no trailing slash).
  std::string dir() const { return dir_.string(); }
  bool opened() const { return state_ != State::kStaging; }
  bool committed() const { return state_ == State::kDone; }
  /// The staging folders of killed writers that the constructor removed.
  const std::vector<std::filesystem::path>& removed_leftovers() const { return leftovers_; }

  /// The inputs are good and the writer has started: from now on its end is swapped in, however
  /// it ends (Unfinished). The folder's other files are linked into the staging folder.
  void Open();
  /// Flushes the staging folder, links in the folder's other files, swaps it into place and
  /// removes the old folder; the lock is released. Once. @throws WriteError (the staging folder
  /// is kept then, and the message names it).
  void Commit();

  /// `text` with the staging folder's path replaced by the folder's (messages name final places).
  std::string InFinalTerms(std::string_view text) const;

 private:
  enum class State : std::uint8_t { kStaging, kOpened, kDone };
  void RemoveLeftovers();
  void Abandon();
  std::filesystem::path dir_, absolute_, staging_, made_;  // made_: the topmost folder this start made
  OwnedNames owned_;
  Unfinished unfinished_;
  std::optional<FolderLock> lock_;
  std::vector<std::filesystem::path> leftovers_;
  State state_ = State::kStaging;
};

}  // namespace mexi
