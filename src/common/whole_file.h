#pragma once
// An output is whole or absent: written under a temporary name beside its final one, flushed to
// the disk (fsync) and renamed only then, so a reader never sees half a file under the real name.
//
// WriteWholeFile does it for a text held in memory; PendingFile for a file that another library
// writes (OpenCV, libsndfile, ffmpeg) under the temporary name; StreamedFile for one written a
// piece at a time (the trace). A file that is not committed is removed when its owner dies.

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <system_error>
#include <utility>

namespace mexi {

/// A write, a flush or a rename of an output failed (ENOSPC, EIO, EFBIG, ...): the run cannot be
/// completed (exit code 3 at the CLI). what(): "cannot write <path>: <reason>".
class WriteError : public std::system_error {
 public:
  WriteError(int error, std::string what) : std::system_error(error, std::generic_category()), what_(std::move(what)) {}
  // the message as given (std::system_error would append the reason a second time)
  const char* what() const noexcept override { return what_.c_str(); }

 private:
  std::string what_;
};

/// Writes `text` to `path` through `path.part`. @throws WriteError naming the path when a write,
/// the flush or the rename fails; the partial file is removed then.
void WriteWholeFile(const std::filesystem::path& path, std::string_view text);

/// Flushes an existing file to the disk. @throws WriteError.
void SyncFile(const std::filesystem::path& path);

/// Flushes a folder's entries (names made, renamed or removed in it) to the disk; best effort.
void SyncDirectory(const std::filesystem::path& dir);

/// An output under its temporary name until Commit. Destroyed uncommitted, it removes the file.
class PendingFile {
 public:
  /// `part`: the temporary name; empty: `path` + ".part".
  explicit PendingFile(std::filesystem::path path, std::filesystem::path part = {});
  ~PendingFile();
  PendingFile(PendingFile&& other) noexcept;
  PendingFile& operator=(PendingFile&&) = delete;
  PendingFile(const PendingFile&) = delete;
  PendingFile& operator=(const PendingFile&) = delete;

  const std::filesystem::path& path() const { return path_; }
  const std::filesystem::path& part() const { return part_; }
  /// Flushes the temporary file and renames it to path(). @throws WriteError (the temporary file
  /// is removed then).
  void Commit();
  /// Removes the temporary file (nothing happens after a Commit).
  void Discard();
  bool done() const { return done_; }

 private:
  std::filesystem::path path_, part_;
  bool done_ = false;
};

/// A file written piece by piece under `path.part`; every Append is whole or not there.
class StreamedFile {
 public:
  /// Creates `path.part`. @throws WriteError.
  explicit StreamedFile(std::filesystem::path path);
  ~StreamedFile();
  StreamedFile(const StreamedFile&) = delete;
  StreamedFile& operator=(const StreamedFile&) = delete;

  /// Appends `bytes`. @throws WriteError; the file is cut back to its size before this call
  /// then, so that it holds whole pieces only.
  void Append(std::string_view bytes);
  /// Flushes, closes and renames the file to its final name. @throws WriteError (the temporary
  /// file is removed then).
  void Commit();
  /// Closes and removes the temporary file.
  void Discard();
  bool open() const { return fd_ >= 0; }
  std::size_t size() const { return size_; }
  const std::filesystem::path& path() const { return pending_.path(); }

 private:
  void CloseFd();
  PendingFile pending_;
  int fd_ = -1;
  std::size_t size_ = 0;
};

}  // namespace mexi
