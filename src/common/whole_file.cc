#include "common/whole_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace mexi {

namespace {

std::string Reason(int error) { return std::strerror(error); }

[[noreturn]] void Fail(int error, const std::filesystem::path& part, const std::filesystem::path& path) {
  std::error_code ignored;
  std::filesystem::remove(part, ignored);
  throw WriteError(error, "cannot write " + path.string() + ": " + Reason(error));
}

// the whole of `bytes` to fd; 0 or the errno of the write that failed
int WriteAll(int fd, std::string_view bytes) {
  while (!bytes.empty()) {
    const ssize_t n = ::write(fd, bytes.data(), bytes.size());
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return n < 0 ? errno : EIO;
    bytes.remove_prefix(static_cast<std::size_t>(n));
  }
  return 0;
}

// the folder's entry for a renamed file reaches the disk too
void SyncFolder(const std::filesystem::path& file) { SyncDirectory(file.has_parent_path() ? file.parent_path() : "."); }

void Rename(const std::filesystem::path& part, const std::filesystem::path& path) {
  std::error_code ec;
  std::filesystem::rename(part, path, ec);
  if (ec) Fail(ec.value(), part, path);
  SyncFolder(path);
}

}  // namespace

void WriteWholeFile(const std::filesystem::path& path, std::string_view text) {
  const std::filesystem::path part = path.string() + ".part";
  const int fd = ::open(part.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) Fail(errno, part, path);
  if (const int error = WriteAll(fd, text); error != 0) {
    ::close(fd);
    Fail(error, part, path);
  }
  const int flush_error = ::fsync(fd) == 0 ? 0 : errno;
  const int close_error = ::close(fd) == 0 ? 0 : errno;
  if (flush_error != 0 || close_error != 0) Fail(flush_error != 0 ? flush_error : close_error, part, path);
  Rename(part, path);
}

void SyncDirectory(const std::filesystem::path& dir) {
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

void SyncFile(const std::filesystem::path& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw WriteError(errno, "cannot write " + path.string() + ": " + Reason(errno));
  const int flush_error = ::fsync(fd) == 0 ? 0 : errno;
  ::close(fd);
  if (flush_error != 0) throw WriteError(flush_error, "cannot write " + path.string() + ": " + Reason(flush_error));
}

PendingFile::PendingFile(std::filesystem::path path, std::filesystem::path part)
    : path_(std::move(path)), part_(part.empty() ? std::filesystem::path(path_.string() + ".part") : std::move(part)) {}

PendingFile::PendingFile(PendingFile&& other) noexcept
    : path_(std::move(other.path_)), part_(std::move(other.part_)), done_(other.done_) {
  other.done_ = true;
}

PendingFile::~PendingFile() { Discard(); }

void PendingFile::Commit() {
  if (done_) return;
  done_ = true;
  try {
    SyncFile(part_);
  } catch (const WriteError& e) {
    Fail(e.code().value(), part_, path_);
  }
  Rename(part_, path_);
}

void PendingFile::Discard() {
  if (done_) return;
  done_ = true;
  std::error_code ignored;
  std::filesystem::remove(part_, ignored);
}

StreamedFile::StreamedFile(std::filesystem::path path) : pending_(std::move(path)) {
  fd_ = ::open(pending_.part().c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd_ < 0) Fail(errno, pending_.part(), pending_.path());
}

StreamedFile::~StreamedFile() { Discard(); }

void StreamedFile::CloseFd() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

void StreamedFile::Append(std::string_view bytes) {
  if (fd_ < 0) throw WriteError(EBADF, "cannot write " + path().string() + ": the file is closed");
  if (const int error = WriteAll(fd_, bytes); error != 0) {
    // a piece written in part is taken back: the file holds whole pieces only
    if (::ftruncate(fd_, static_cast<off_t>(size_)) == 0) ::lseek(fd_, static_cast<off_t>(size_), SEEK_SET);
    throw WriteError(error, "cannot write " + path().string() + ": " + Reason(error));
  }
  size_ += bytes.size();
}

void StreamedFile::Commit() {
  if (fd_ < 0) return;
  const int flush_error = ::fsync(fd_) == 0 ? 0 : errno;
  const int close_error = ::close(fd_) == 0 ? 0 : errno;
  fd_ = -1;
  if (flush_error != 0 || close_error != 0) {
    pending_.Discard();
    const int error = flush_error != 0 ? flush_error : close_error;
    throw WriteError(error, "cannot write " + path().string() + ": " + Reason(error));
  }
  pending_.Commit();
}

void StreamedFile::Discard() {
  CloseFd();
  pending_.Discard();
}

}  // namespace mexi
