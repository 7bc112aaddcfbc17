#pragma once
// Images written whole or not at all: under a temporary name that keeps the extension (OpenCV
// picks the format from it), renamed into place once written; through the media plugin. And
// images read with one clear error for a file that is missing, too large or no image.

#include <cstddef>
#include <opencv2/core.hpp>
#include <string>

namespace mexi {

/// Writes `image` to `path` (format from its extension). @throws WriteError.
void WriteImageFile(const std::string& path, const cv::Mat& image);

/// The largest image file read (256 MiB).
inline constexpr std::size_t kMaxImageFileBytes = std::size_t{256} << 20;

/// The file's own check (missing, a FIFO, a device, larger than max_bytes) as an InputError
/// whose message starts with `taken_for` ("cannot read the image", "cannot open the video").
void CheckMediaFile(const std::string& path, std::size_t max_bytes, const char* taken_for);

/// An image file decoded as 8-bit BGR. @throws InputError (path, line 0) when it cannot be.
cv::Mat ReadImageFile(const std::string& path);

}  // namespace mexi
