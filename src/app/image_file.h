#pragma once
// Images written whole or not at all: under a temporary name that keeps the extension (OpenCV
// picks the format from it), renamed into place once written; through the media plugin.

#include <opencv2/core.hpp>
#include <string>

namespace mexi {

/// Writes `image` to `path` (format from its extension). @throws WriteError.
void WriteImageFile(const std::string& path, const cv::Mat& image);

}  // namespace mexi
