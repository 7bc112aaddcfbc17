// PNG files written with libpng in the process itself: no plugin to load for a run's plot
// (media_io.h, WritePng).
#include <png.h>
#include <zlib.h>

#include <cstdio>
#include <vector>

#include "sim/media_io.h"

namespace mexi::media {

namespace {

// libpng reports an error by longjmp to here: nothing with a destructor lives in this frame
bool Encode(png_structp png, png_infop info, std::FILE* file, const cv::Mat& image, png_bytepp rows) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_init_io(png, file);
  const int color_type = image.channels() == 1   ? PNG_COLOR_TYPE_GRAY
                         : image.channels() == 3 ? PNG_COLOR_TYPE_RGB
                                                 : PNG_COLOR_TYPE_RGB_ALPHA;
  png_set_IHDR(png, info, static_cast<png_uint_32>(image.cols), static_cast<png_uint_32>(image.rows), 8, color_type,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  // OpenCV's defaults for imwrite: fast, run-length strategy
  png_set_compression_level(png, 1);
  png_set_compression_strategy(png, Z_RLE);
  png_write_info(png, info);
  if (image.channels() != 1) png_set_bgr(png);
  png_write_image(png, rows);
  png_write_end(png, nullptr);
  return true;
}

void Quiet(png_structp, png_const_charp) {}

}  // namespace

bool PngWritable(const cv::Mat& image) {
  return !image.empty() && image.depth() == CV_8U &&
         (image.channels() == 1 || image.channels() == 3 || image.channels() == 4);
}

bool WritePng(const std::string& path, const cv::Mat& image) {
  if (!PngWritable(image)) return false;
  std::vector<png_bytep> rows(image.rows);
  for (int r = 0; r < image.rows; ++r) rows[r] = const_cast<png_bytep>(image.ptr<png_byte>(r));
  std::FILE* file = std::fopen(path.c_str(), "wb");
  if (file == nullptr) return false;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, Quiet);
  png_infop info = png != nullptr ? png_create_info_struct(png) : nullptr;
  bool written = info != nullptr && Encode(png, info, file, image, rows.data());
  png_destroy_write_struct(&png, &info);
  written = std::fflush(file) == 0 && std::ferror(file) == 0 && written;
  return std::fclose(file) == 0 && written;
}

}  // namespace mexi::media
