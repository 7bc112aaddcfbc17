#include "outputs/image_file.h"

#include <cerrno>
#include <cstring>
#include <filesystem>

#include <fmt/format.h>
#include <opencv2/imgcodecs.hpp>

#include "common/input_error.h"
#include "common/whole_file.h"
#include "sim/media_io.h"
#include "sim/scene_builder.h"

namespace mexi {

void WriteImageFile(const std::string& path, const cv::Mat& image) {
  const std::filesystem::path final_path(path);
  PendingFile file(final_path,
                   final_path.parent_path() / (final_path.stem().string() + ".part" + final_path.extension().string()));
  errno = 0;
  bool written = false;
  try {
    // PNG without the plugin (media_io.h); other formats through OpenCV's imwrite
    const bool png = final_path.extension() == ".png" && media::PngWritable(image);
    written = png ? media::WritePng(file.part().string(), image) : media::WriteImage(file.part().string(), image);
  } catch (const cv::Exception&) {
  }
  if (!written) {
    const int error = errno != 0 ? errno : EIO;
    throw WriteError(error, "cannot write " + path + ": " + std::strerror(error));
  }
  file.Commit();
}

void CheckMediaFile(const std::string& path, std::size_t max_bytes, const char* taken_for) {
  try {
    CheckInputFile(path, max_bytes);
  } catch (const InputError& e) {
    throw InputError(path, 0, fmt::format("{}: {}", taken_for, e.message()));
  }
}

cv::Mat ReadImageFile(const std::string& path) {
  CheckMediaFile(path, kMaxImageFileBytes, "cannot read the image");
  cv::Mat image = DecodeImageQuietly(ReadInputFile(path, kMaxImageFileBytes), cv::IMREAD_COLOR);
  if (image.empty()) throw InputError(path, 0, "cannot read the image: cannot decode it (corrupt or not an image)");
  return image;
}

}  // namespace mexi
