#include "common/input_error.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace mexi {

namespace {
std::string Format(const std::string& file, int line, const std::string& what) {
  if (line > 0) return fmt::format("{}:{}: {}", file, line, what);
  return fmt::format("{}: {}", file, what);
}

std::string SizeText(std::size_t bytes) {
  if (bytes >= (1u << 20)) return fmt::format("{:.1f} MiB", bytes / 1048576.0);
  return fmt::format("{} KiB", (bytes + 1023) / 1024);
}

std::string KindOf(mode_t mode) {
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISFIFO(mode)) return "a FIFO (named pipe)";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

// the type and size checks on a stat result, shared by the path and the descriptor checks
void CheckStat(const std::string& path, const struct stat& st, std::size_t max_bytes) {
  if (S_ISDIR(st.st_mode)) throw InputError(path, 0, "is a directory, not a file");
  if (!S_ISREG(st.st_mode)) throw InputError(path, 0, fmt::format("is {}, not a regular file", KindOf(st.st_mode)));
  if (static_cast<std::size_t>(st.st_size) > max_bytes) {
    throw InputError(
        path, 0, fmt::format("is {}, over the {} an input file may have", SizeText(st.st_size), SizeText(max_bytes)));
  }
}
}  // namespace

InputError::InputError(std::string file, int line, const std::string& what)
    : std::runtime_error(Format(file, line, what)), file_(std::move(file)), line_(line), message_(what) {}

void CheckInputFile(const std::string& path, std::size_t max_bytes) {
  struct stat st {};
  // stat, not open: opening a FIFO blocks until a writer comes
  if (::stat(path.c_str(), &st) != 0) {
    const int error = errno;
    throw InputError(path, 0,
                     error == ENOENT ? std::string("cannot open the file (missing)")
                                     : fmt::format("cannot open the file ({})", std::strerror(error)));
  }
  CheckStat(path, st, max_bytes);
}

std::string ReadInputFile(const std::string& path, std::size_t max_bytes) {
  CheckInputFile(path, max_bytes);
  // O_NONBLOCK: if the path was swapped for a FIFO since the stat, open still returns at once
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) throw InputError(path, 0, fmt::format("cannot open the file ({})", std::strerror(errno)));
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode) || static_cast<std::size_t>(st.st_size) > max_bytes) {
    ::close(fd);
    CheckInputFile(path, max_bytes);  // names what it is now
    throw InputError(path, 0, "changed while it was read");
  }
  std::string text(static_cast<std::size_t>(st.st_size), '\0');
  std::size_t done = 0;
  char extra = 0;
  for (;;) {
    // one byte past the stat's size says the file grew: refused rather than read without end
    char* at = done < text.size() ? text.data() + done : &extra;
    const ssize_t n = ::read(fd, at, done < text.size() ? text.size() - done : 1);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const int error = errno;
      ::close(fd);
      throw InputError(path, 0, fmt::format("cannot read the file ({})", std::strerror(error)));
    }
    if (n == 0) break;
    if (done >= text.size()) {
      ::close(fd);
      throw InputError(path, 0, "grew while it was read");
    }
    done += static_cast<std::size_t>(n);
  }
  ::close(fd);
  text.resize(done);
  return text;
}

}  // namespace mexi
