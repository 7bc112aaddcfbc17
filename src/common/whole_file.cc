#include "common/whole_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <system_error>

namespace mexi {

namespace {
[[noreturn]] void Fail(int error, const std::filesystem::path& part, const std::string& what) {
  std::error_code ignored;
  std::filesystem::remove(part, ignored);
  throw std::system_error(error, std::generic_category(), what);
}
}  // namespace

void WriteWholeFile(const std::filesystem::path& path, std::string_view text) {
  const std::filesystem::path part = path.string() + ".part";
  const int fd = ::open(part.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) Fail(errno, part, "cannot write " + path.string());
  while (!text.empty()) {
    const ssize_t n = ::write(fd, text.data(), text.size());
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int error = n < 0 ? errno : EIO;
      ::close(fd);
      Fail(error, part, "cannot write " + path.string());
    }
    text.remove_prefix(static_cast<std::size_t>(n));
  }
  const int flush_error = ::fsync(fd) == 0 ? 0 : errno;
  const int close_error = ::close(fd) == 0 ? 0 : errno;
  if (flush_error != 0 || close_error != 0) {
    Fail(flush_error != 0 ? flush_error : close_error, part, "cannot write " + path.string());
  }
  std::error_code ec;
  std::filesystem::rename(part, path, ec);
  if (ec) Fail(ec.value(), part, "cannot rename " + part.string() + " to " + path.string());
}

}  // namespace mexi
