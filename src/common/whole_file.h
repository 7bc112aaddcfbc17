#pragma once
// An output is whole or absent: written under a temporary name beside its final one, flushed to
// the disk (fsync) and renamed only then, so a reader never sees half a file under the real name.

#include <filesystem>
#include <string_view>

namespace mexi {

/// Writes `text` to `path` through `path.part`. @throws std::system_error naming the path when
/// a write, the flush or the rename fails; the partial file is removed then.
void WriteWholeFile(const std::filesystem::path& path, std::string_view text);

}  // namespace mexi
