#include "outputs/output_folder.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <signal.h>
#include <spdlog/spdlog.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>
#include <thread>

#include "common/input_error.h"
#include "common/whole_file.h"
#include "outputs/kill_point.h"

namespace mexi {

namespace fs = std::filesystem;

bool OwnedNames::Owns(const std::string& name) const {
  if (std::find(names.begin(), names.end(), name) != names.end()) return true;
  return std::any_of(suffixes.begin(), suffixes.end(), [&](const std::string& s) {
    return name.size() > s.size() && name.compare(name.size() - s.size(), s.size(), s) == 0;
  });
}

const OwnedNames& RunOutputNames() {
  static const OwnedNames owned{
      {"trace.csv", "summary.json", "state.png", "video.mp4", "speech.wav", "report.html", "scene.xml", "assets",
       "said", "mux.log", "trace.csv.part", "summary.json.part", "state.part.png", "video.partial.mp4",
       "video.sound.mp4", "speech.wav.part", "report.html.part", "scene.xml.part"},
      {}};
  return owned;
}

namespace {

fs::path WithoutTrailingSlash(fs::path p) {
  p = p.lexically_normal();
  if (!p.has_filename() && p.has_parent_path()) p = p.parent_path();  // "out/x/" -> "out/x"
  return p;
}

// the topmost folder of `p`'s that does not exist yet (empty: all exist)
fs::path TopmostMissing(const fs::path& p) {
  fs::path made;
  std::error_code ec;
  for (fs::path q = p; !q.empty() && !fs::exists(q, ec); q = q.parent_path()) {
    made = q;
    if (q == q.parent_path()) break;
  }
  return made;
}

[[noreturn]] void CannotWrite(const fs::path& path, int error, const std::string& what = "") {
  throw WriteError(error, fmt::format("cannot write {}: {}{}", path.string(), what, std::strerror(error)));
}

// ------------------------------------------------------------------------------------------
// the lock

std::string ThisCommandLine() {
  std::ifstream in("/proc/self/cmdline", std::ios::binary);
  std::string words((std::istreambuf_iterator<char>(in)), {});
  while (!words.empty() && words.back() == '\0') words.pop_back();
  std::replace(words.begin(), words.end(), '\0', ' ');
  std::replace(words.begin(), words.end(), '\n', ' ');
  constexpr std::size_t kMaxChars = 240;
  if (words.size() > kMaxChars) words = words.substr(0, kMaxChars) + "...";
  return words;
}

bool Runs(pid_t pid) { return pid > 0 && (::kill(pid, 0) == 0 || errno == EPERM); }

std::string ReadAll(int fd) {
  std::string text;
  char buffer[4096];
  for (off_t at = 0;; at += static_cast<off_t>(sizeof buffer)) {
    const ssize_t n = ::pread(fd, buffer, sizeof buffer, at);
    if (n <= 0) break;
    text.append(buffer, static_cast<std::size_t>(n));
    if (text.size() > (1u << 16)) break;
  }
  return text;
}

// "pid N (command)" of a holder that still runs, from the lock file's lines "N command"
std::optional<std::string> RunningHolder(int fd) {
  std::istringstream lines(ReadAll(fd));
  for (std::string line; std::getline(lines, line);) {
    const std::size_t space = line.find(' ');
    const pid_t pid = static_cast<pid_t>(std::atol(line.substr(0, space).c_str()));
    if (!Runs(pid)) continue;
    const std::string command = space == std::string::npos ? "" : line.substr(space + 1);
    return command.empty() ? fmt::format("pid {}", pid) : fmt::format("pid {} ({})", pid, command);
  }
  return std::nullopt;
}

// who holds the lock; a holder that has just taken it may not have written its line yet
std::string Holder(int fd) {
  for (int attempt = 0; attempt < 20; ++attempt) {
    if (const auto holder = RunningHolder(fd)) return *holder;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return "another process";
}

bool SameFile(int fd, const fs::path& path) {
  struct stat open_file {
  }, named{};
  return ::fstat(fd, &open_file) == 0 && ::stat(path.c_str(), &named) == 0 && open_file.st_ino == named.st_ino &&
         open_file.st_dev == named.st_dev;
}

// ------------------------------------------------------------------------------------------
// the folder's other files, carried from the old folder into the new one

// `to` becomes `from`'s tree of hard links (a copy where the file system has none); what is
// there already as the same file stays
void Mirror(const fs::path& from, const fs::path& to) {
  std::error_code ec;
  const fs::file_status status = fs::symlink_status(from, ec);
  if (fs::is_directory(status)) {
    fs::create_directory(to, ec);
    for (const auto& entry : fs::directory_iterator(from, ec)) Mirror(entry.path(), to / entry.path().filename());
  } else if (fs::is_regular_file(status)) {
    if (fs::equivalent(from, to, ec)) return;
    fs::remove(to, ec);
    fs::create_hard_link(from, to, ec);
    if (ec) fs::copy_file(from, to, ec);
  } else if (fs::is_symlink(status) && !fs::exists(fs::symlink_status(to, ec))) {
    fs::copy_symlink(from, to, ec);
  }
}

// the entries of `from` that the writer does not own, mirrored into `to`
void MirrorOthers(const fs::path& from, const fs::path& to, const OwnedNames& owned) {
  std::error_code ec;
  if (!fs::is_directory(from, ec)) return;
  for (const auto& entry : fs::directory_iterator(from, ec)) {
    const std::string name = entry.path().filename().string();
    if (!owned.Owns(name)) Mirror(entry.path(), to / name);
  }
}

// every regular file of the writer's under `dir` on the disk, and the folders' entries
void SyncTree(const fs::path& dir, const OwnedNames& owned) {
  std::error_code ec;
  for (const auto& top : fs::directory_iterator(dir)) {
    if (!owned.Owns(top.path().filename().string())) continue;
    if (top.is_regular_file(ec)) SyncFile(top.path());
    if (!top.is_directory(ec)) continue;
    for (const auto& entry : fs::recursive_directory_iterator(top.path())) {
      if (entry.is_regular_file(ec)) SyncFile(entry.path());
    }
  }
  SyncDirectory(dir);
}

int Exchange(const fs::path& a, const fs::path& b) {
  return ::renameat2(AT_FDCWD, a.c_str(), AT_FDCWD, b.c_str(), RENAME_EXCHANGE) == 0 ? 0 : errno;
}

int MoveNew(const fs::path& from, const fs::path& to) {
  return ::renameat2(AT_FDCWD, from.c_str(), AT_FDCWD, to.c_str(), RENAME_NOREPLACE) == 0 ? 0 : errno;
}

// the file system has no RENAME_EXCHANGE (or no renameat2 flags at all)
bool CannotExchange(int error) { return error == EINVAL || error == ENOSYS || error == ENOTSUP; }

fs::path SwapAside(const fs::path& staging, const fs::path& dir, const fs::path& aside) {
  std::error_code ec;
  fs::remove_all(aside, ec);
  const bool had_old = ::rename(dir.c_str(), aside.c_str()) == 0;
  if (!had_old && errno != ENOENT) CannotWrite(dir, errno, "cannot move the old folder aside: ");
  // between the two renames the folder is absent: a reader sees nothing, never a mix
  if (::rename(staging.c_str(), dir.c_str()) != 0) {
    const int error = errno;
    if (had_old) ::rename(aside.c_str(), dir.c_str());
    CannotWrite(dir, error, fmt::format("cannot move {} into place: ", staging.string()));
  }
  return had_old ? aside : fs::path();
}

}  // namespace

// ------------------------------------------------------------------------------------------

FolderLock::FolderLock(const fs::path& dir, LockKind kind)
    : path_(dir.parent_path() / fmt::format(".{}.lock", dir.filename().string())), kind_(kind) {
  // a holder removes the file when it leaves: the file locked must still be the one named
  for (int attempt = 0; fd_ < 0; ++attempt) {
    const int fd = ::open(path_.c_str(), O_RDWR | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
    if (fd < 0) {
      throw InputError(dir.string(), 0,
                       fmt::format("cannot create the folder's lock {}: {}", path_.string(), std::strerror(errno)));
    }
    if (::flock(fd, (kind == LockKind::kShared ? LOCK_SH : LOCK_EX) | LOCK_NB) != 0) {
      const int error = errno;
      const std::string holder = error == EWOULDBLOCK ? Holder(fd) : "";
      ::close(fd);
      if (error != EWOULDBLOCK) {
        throw InputError(dir.string(), 0, fmt::format("cannot lock {}: {}", path_.string(), std::strerror(error)));
      }
      throw InputError(
          dir.string(), 0,
          fmt::format("in use by {}, which holds {}; wait for it to end or stop it", holder, path_.string()));
    }
    if (SameFile(fd, path_)) {
      fd_ = fd;
    } else {
      ::close(fd);
      if (attempt > 100) throw InputError(dir.string(), 0, "cannot lock " + path_.string() + ": it keeps changing");
    }
  }
  // the exclusive holder's line alone; each shared holder adds its own
  if (kind == LockKind::kExclusive && ::ftruncate(fd_, 0) != 0) return;
  const std::string line = fmt::format("{} {}\n", ::getpid(), ThisCommandLine());
  if (::write(fd_, line.data(), line.size()) < 0) return;  // the message loses a name, the lock holds
}

FolderLock::~FolderLock() {
  // the last holder takes the file away (a shared holder that is not the last leaves it)
  if (kind_ == LockKind::kExclusive || ::flock(fd_, LOCK_EX | LOCK_NB) == 0) ::unlink(path_.c_str());
  ::close(fd_);
}

fs::path SwapFolders(const fs::path& staging, const fs::path& dir, const fs::path& aside, SwapMethod method) {
  if (method == SwapMethod::kAside) return SwapAside(staging, dir, aside);
  for (int attempt = 0; attempt < 3; ++attempt) {
    const int error = Exchange(staging, dir);
    if (error == 0) return staging;
    if (CannotExchange(error)) return SwapAside(staging, dir, aside);
    if (error != ENOENT) CannotWrite(dir, error, fmt::format("cannot swap {} into place: ", staging.string()));
    // no old folder: the new one moves in, unless one was made meanwhile
    const int moved = MoveNew(staging, dir);
    if (moved == 0) return {};
    if (CannotExchange(moved)) return SwapAside(staging, dir, aside);
    if (moved != EEXIST) CannotWrite(dir, moved, fmt::format("cannot move {} into place: ", staging.string()));
  }
  CannotWrite(dir, EBUSY, "the folder keeps appearing and going: ");
}

// ------------------------------------------------------------------------------------------

OutputFolder::OutputFolder(const std::string& dir, OwnedNames owned, Unfinished unfinished)
    : dir_(WithoutTrailingSlash(dir)), owned_(std::move(owned)), unfinished_(unfinished) {
  std::error_code ec;
  if (fs::exists(dir_, ec) && !fs::is_directory(dir_, ec)) {
    throw InputError(dir_.string(), 0, "the output folder is a file");
  }
  if (fs::exists(dir_, ec) && access(dir_.c_str(), W_OK) != 0) {
    throw InputError(dir_.string(), 0, "the output folder is not writable");
  }
  // a link to a folder: the folder it names is swapped, the link stays
  absolute_ = fs::is_symlink(dir_, ec) ? fs::canonical(dir_, ec) : WithoutTrailingSlash(fs::absolute(dir_));
  if (absolute_.empty()) throw InputError(dir_.string(), 0, "the output folder is a link to nothing");
  const fs::path parent = absolute_.parent_path();
  made_ = TopmostMissing(parent);
  fs::create_directories(parent, ec);
  if (fs::is_directory(parent, ec) && access(parent.c_str(), W_OK) != 0) {
    Abandon();
    throw InputError(dir_.string(), 0, "the folder it is in is not writable (a run is staged beside its folder)");
  }
  try {
    lock_.emplace(absolute_, LockKind::kExclusive);
  } catch (const InputError&) {
    Abandon();
    throw;
  }
  RemoveLeftovers();
  staging_ = parent / fmt::format(".{}.staging-{}", absolute_.filename().string(), ::getpid());
  fs::remove_all(staging_, ec);
  if (!fs::create_directory(staging_, ec)) {
    Abandon();
    throw InputError(dir_.string(), 0, "cannot create the output folder: " + ec.message());
  }
  KillPoint("locked");
}

OutputFolder::~OutputFolder() {
  if (state_ == State::kOpened && unfinished_ == Unfinished::kSwapIn) {
    try {
      Commit();
    } catch (const std::exception& e) {
      spdlog::error("{}", e.what());
    }
    return;
  }
  if (state_ != State::kDone) Abandon();
}

void OutputFolder::RemoveLeftovers() {
  const std::string name = absolute_.filename().string();
  std::error_code ec;
  std::vector<fs::path> found;
  for (const auto& entry : fs::directory_iterator(absolute_.parent_path(), ec)) {
    const std::string other = entry.path().filename().string();
    for (const char* kind : {"staging", "old", "starting"}) {
      const std::string prefix = fmt::format(".{}.{}-", name, kind);
      const bool pid_follows = other.size() > prefix.size() && other.rfind(prefix, 0) == 0 &&
                               other.find_first_not_of("0123456789", prefix.size()) == std::string::npos;
      if (pid_follows) found.push_back(entry.path());
    }
  }
  // only the lock's holder stages: what is there was left by a writer that did not end
  for (const fs::path& leftover : found) {
    fs::remove_all(leftover, ec);
    const std::string pid = leftover.filename().string().substr(leftover.filename().string().rfind('-') + 1);
    spdlog::warn("removed {}, left by a writer into {} that did not end (pid {})", leftover.string(), dir_.string(),
                 pid);
    leftovers_.push_back(leftover);
  }
}

void OutputFolder::Abandon() {
  std::error_code ec;
  if (!staging_.empty()) fs::remove_all(staging_, ec);
  lock_.reset();
  if (!made_.empty()) fs::remove_all(made_, ec);
  state_ = State::kDone;
}

void OutputFolder::Open() {
  if (state_ != State::kStaging) return;
  // the folder's other files are there from the start (a run's report links a batch's run.log)
  MirrorOthers(absolute_, staging_, owned_);
  state_ = State::kOpened;
}

void OutputFolder::Commit() {
  if (state_ == State::kDone) return;
  state_ = State::kDone;
  SyncTree(staging_, owned_);
  MirrorOthers(absolute_, staging_, owned_);
  KillPoint("swap");
  const fs::path aside = absolute_.parent_path() / fmt::format(".{}.old-{}", absolute_.filename().string(), ::getpid());
  const fs::path old = SwapFolders(staging_, absolute_, aside, SwapMethod::kExchange);
  SyncDirectory(absolute_.parent_path());
  KillPoint("swapped");
  std::error_code ec;
  if (!old.empty()) {
    // what the old folder got since the links were made (a file made in the last moment)
    for (const auto& entry : fs::directory_iterator(old, ec)) {
      const std::string name = entry.path().filename().string();
      if (!owned_.Owns(name) && !fs::exists(fs::symlink_status(absolute_ / name, ec))) {
        fs::rename(entry.path(), absolute_ / name, ec);
      }
    }
    fs::remove_all(old, ec);
  }
  lock_.reset();
}

std::string OutputFolder::InFinalTerms(std::string_view text) const {
  std::string out(text);
  const std::string from = staging_.string(), to = dir_.string();
  if (from.empty()) return out;
  for (std::size_t at = out.find(from); at != std::string::npos; at = out.find(from, at + to.size())) {
    out.replace(at, from.size(), to);
  }
  return out;
}

}  // namespace mexi
