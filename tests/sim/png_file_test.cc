// PNG files written with libpng: the pixels OpenCV reads back are the ones written.

#include <gtest/gtest.h>

#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "sim/media_io.h"

namespace mexi {
namespace {

namespace fs = std::filesystem;

int Differing(const cv::Mat& a, const cv::Mat& b) {
  if (a.size() != b.size() || a.type() != b.type()) return -1;
  cv::Mat diff;
  cv::absdiff(a, b, diff);
  return cv::countNonZero(diff.reshape(1));
}

TEST(PngFileTest, GreyBgrAndBgraComeBackAsWritten) {
  const fs::path dir = fs::temp_directory_path() / "mexi_png_test";
  fs::create_directories(dir);
  cv::RNG random(3);
  for (const int type : {CV_8UC1, CV_8UC3, CV_8UC4}) {
    cv::Mat image(37, 53, type);
    random.fill(image, cv::RNG::UNIFORM, 0, 256);
    const std::string path = (dir / ("image_" + std::to_string(image.channels()) + ".png")).string();
    ASSERT_TRUE(media::PngWritable(image));
    ASSERT_TRUE(media::WritePng(path, image)) << path;
    EXPECT_EQ(Differing(cv::imread(path, cv::IMREAD_UNCHANGED), image), 0) << image.channels() << " channels";
  }
  // a view into a bigger image: its rows are not contiguous
  cv::Mat big(60, 80, CV_8UC3);
  random.fill(big, cv::RNG::UNIFORM, 0, 256);
  const cv::Mat view = big(cv::Rect(7, 5, 31, 20));
  ASSERT_TRUE(media::WritePng((dir / "view.png").string(), view));
  EXPECT_EQ(Differing(cv::imread((dir / "view.png").string()), view), 0);
  EXPECT_FALSE(media::Loaded()) << "libpng, not OpenCV's codecs, wrote them";
}

TEST(PngFileTest, WhatItCannotWriteIsRefused) {
  EXPECT_FALSE(media::PngWritable(cv::Mat(4, 4, CV_16UC1, cv::Scalar(7))));
  EXPECT_FALSE(media::PngWritable(cv::Mat()));
  EXPECT_FALSE(media::WritePng("/nonexistent_dir/x.png", cv::Mat(4, 4, CV_8UC3, cv::Scalar(1, 2, 3))));
  EXPECT_FALSE(fs::exists("/nonexistent_dir/x.png"));
}

}  // namespace
}  // namespace mexi
