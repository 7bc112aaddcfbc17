// A write failure for tests, injected from outside the binary (LD_PRELOAD): every write to a file
// whose name starts with MEXI_FAIL_WRITES_TO fails with ENOSPC, as on a full disk, once the
// file has MEXI_FAIL_WRITES_AFTER bytes (default 0: at its first write). Whoever writes it, the
// project's own code (write), libstdc++'s streams (write), libpng (fwrite), libsndfile and
// FFmpeg (write), in `mexi` and in the ffmpeg it starts (the environment is inherited).
//
// Only what the tests need: open/openat/creat/fopen mark a file, write/writev/pwrite/fwrite
// fail on a marked one, close unmarks it.

#include <dlfcn.h>
#include <fcntl.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/types.h>
#include <sys/uio.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>

namespace {

constexpr int kMaxFd = 65536;
// per descriptor: 0 not a marked file (as zero-initialised), else 1 + the bytes let through
std::atomic<long> g_marked[kMaxFd];

const char* Target() {
  static const char* target = getenv("MEXI_FAIL_WRITES_TO");
  return target != nullptr && *target != '\0' ? target : nullptr;
}

long Allowance() {
  static const long after = [] {
    const char* v = getenv("MEXI_FAIL_WRITES_AFTER");
    return v != nullptr ? atol(v) : 0L;
  }();
  return after;
}

bool Matches(const char* path) {
  const char* target = Target();
  if (target == nullptr || path == nullptr) return false;
  const char* slash = strrchr(path, '/');
  const char* name = slash != nullptr ? slash + 1 : path;
  return strncmp(name, target, strlen(target)) == 0;
}

void Mark(int fd, const char* path) {
  if (fd >= 0 && fd < kMaxFd) g_marked[fd].store(Matches(path) ? 1 : 0);
}

void Unmark(int fd) {
  if (fd >= 0 && fd < kMaxFd) g_marked[fd].store(0);
}

// how many of `n` bytes may go to fd: n, fewer, or 0 (then the write fails)
size_t Let(int fd, size_t n) {
  if (fd < 0 || fd >= kMaxFd) return n;
  const long marked = g_marked[fd].load();
  if (marked == 0) return n;
  const long left = Allowance() - (marked - 1);
  const size_t let = left <= 0 ? 0 : (static_cast<size_t>(left) < n ? static_cast<size_t>(left) : n);
  g_marked[fd].fetch_add(static_cast<long>(let));
  return let;
}

template <typename F>
F Next(const char* name) {
  return reinterpret_cast<F>(dlsym(RTLD_NEXT, name));
}

mode_t ModeOf(int flags, va_list args) { return (flags & (O_CREAT | O_TMPFILE)) != 0 ? va_arg(args, mode_t) : 0; }

}  // namespace

extern "C" {

int open(const char* path, int flags, ...) {
  va_list args;
  va_start(args, flags);
  const mode_t mode = ModeOf(flags, args);
  va_end(args);
  static const auto real = Next<int (*)(const char*, int, ...)>("open");
  const int fd = real(path, flags, mode);
  Mark(fd, path);
  return fd;
}

int open64(const char* path, int flags, ...) {
  va_list args;
  va_start(args, flags);
  const mode_t mode = ModeOf(flags, args);
  va_end(args);
  static const auto real = Next<int (*)(const char*, int, ...)>("open64");
  const int fd = real(path, flags, mode);
  Mark(fd, path);
  return fd;
}

int openat(int dir, const char* path, int flags, ...) {
  va_list args;
  va_start(args, flags);
  const mode_t mode = ModeOf(flags, args);
  va_end(args);
  static const auto real = Next<int (*)(int, const char*, int, ...)>("openat");
  const int fd = real(dir, path, flags, mode);
  Mark(fd, path);
  return fd;
}

int openat64(int dir, const char* path, int flags, ...) {
  va_list args;
  va_start(args, flags);
  const mode_t mode = ModeOf(flags, args);
  va_end(args);
  static const auto real = Next<int (*)(int, const char*, int, ...)>("openat64");
  const int fd = real(dir, path, flags, mode);
  Mark(fd, path);
  return fd;
}

int __open_2(const char* path, int flags) { return open(path, flags); }
int __open64_2(const char* path, int flags) { return open64(path, flags); }

int creat(const char* path, mode_t mode) { return open(path, O_CREAT | O_WRONLY | O_TRUNC, mode); }
int creat64(const char* path, mode_t mode) { return open64(path, O_CREAT | O_WRONLY | O_TRUNC, mode); }

FILE* fopen(const char* path, const char* how) {
  static const auto real = Next<FILE* (*)(const char*, const char*)>("fopen");
  FILE* file = real(path, how);
  if (file != nullptr) Mark(fileno(file), path);
  return file;
}

FILE* fopen64(const char* path, const char* how) {
  static const auto real = Next<FILE* (*)(const char*, const char*)>("fopen64");
  FILE* file = real(path, how);
  if (file != nullptr) Mark(fileno(file), path);
  return file;
}

ssize_t write(int fd, const void* data, size_t n) {
  static const auto real = Next<ssize_t (*)(int, const void*, size_t)>("write");
  const size_t let = Let(fd, n);
  if (let == 0 && n > 0) {
    errno = ENOSPC;
    return -1;
  }
  return real(fd, data, let);
}

ssize_t pwrite(int fd, const void* data, size_t n, off_t at) {
  static const auto real = Next<ssize_t (*)(int, const void*, size_t, off_t)>("pwrite");
  const size_t let = Let(fd, n);
  if (let == 0 && n > 0) {
    errno = ENOSPC;
    return -1;
  }
  return real(fd, data, let, at);
}

ssize_t pwrite64(int fd, const void* data, size_t n, off64_t at) {
  static const auto real = Next<ssize_t (*)(int, const void*, size_t, off64_t)>("pwrite64");
  const size_t let = Let(fd, n);
  if (let == 0 && n > 0) {
    errno = ENOSPC;
    return -1;
  }
  return real(fd, data, let, at);
}

ssize_t writev(int fd, const struct iovec* pieces, int count) {
  static const auto real = Next<ssize_t (*)(int, const struct iovec*, int)>("writev");
  size_t n = 0;
  for (int i = 0; i < count; ++i) n += pieces[i].iov_len;
  if (n > 0 && Let(fd, n) < n) {
    errno = ENOSPC;  // all or nothing: enough for what the tests write this way
    return -1;
  }
  return real(fd, pieces, count);
}

size_t fwrite(const void* data, size_t size, size_t count, FILE* file) {
  static const auto real = Next<size_t (*)(const void*, size_t, size_t, FILE*)>("fwrite");
  const size_t n = size * count;
  if (n > 0 && size > 0) {
    const size_t let = Let(fileno(file), n);
    if (let < n) {
      const size_t whole = let / size;
      if (whole > 0) real(data, size, whole, file);
      errno = ENOSPC;
      return whole;
    }
  }
  return real(data, size, count, file);
}

int close(int fd) {
  static const auto real = Next<int (*)(int)>("close");
  Unmark(fd);
  return real(fd);
}

int fclose(FILE* file) {
  static const auto real = Next<int (*)(FILE*)>("fclose");
  Unmark(fileno(file));
  return real(file);
}

}  // extern "C"
