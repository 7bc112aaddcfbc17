// `mexi gallery`: the five expressions differ where a person looks, in the mouth and in the
// brows; gallery.json says where those regions are, and they are where the lips and LEDs are.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string>

#include "test_utils/run_mexi.h"

namespace {

namespace fs = std::filesystem;

class GalleryTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // one folder per process: ctest runs this suite's tests as parallel processes
    out_ = new fs::path(fs::temp_directory_path() / ("mexi_gallery_regions_" + std::to_string(getpid())));
    fs::remove_all(*out_);
    const auto r = mexi::testing::RunMexi("gallery --out " + out_->string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    std::ifstream in(*out_ / "gallery.json");
    index_ = new nlohmann::json(nlohmann::json::parse(in));
  }
  static void TearDownTestSuite() {
    delete out_;
    delete index_;
  }

  // one region of one expression's picture, scaled to a common size so that head posture
  // (the neck moves with the emotion) does not count as a difference
  static cv::Mat Region(const nlohmann::json& e, const char* key, cv::Size size) {
    const cv::Mat img = cv::imread((*out_ / e["image"].get<std::string>()).string());
    const auto b = e[key];
    const cv::Rect box(b[0].get<int>(), b[1].get<int>(), b[2].get<int>() - b[0].get<int>(),
                       b[3].get<int>() - b[1].get<int>());
    cv::Mat scaled;
    cv::resize(img(box), scaled, size, 0, 0, cv::INTER_AREA);
    return scaled;
  }
  static double MeanAbsDiff(const cv::Mat& a, const cv::Mat& b) {
    cv::Mat diff;
    cv::absdiff(a, b, diff);
    const cv::Scalar m = cv::mean(diff);
    return (m[0] + m[1] + m[2]) / 3.0;
  }

  static fs::path* out_;
  static nlohmann::json* index_;
};
fs::path* GalleryTest::out_ = nullptr;
nlohmann::json* GalleryTest::index_ = nullptr;

TEST_F(GalleryTest, RegionsAreWhereTheLipsAndBrowsAre) {
  const auto& expressions = (*index_)["expressions"];
  ASSERT_EQ(expressions.size(), 5u);
  for (const auto& e : expressions) {
    const auto mouth = e["mouth_px"], brows = e["brows_px"];
    EXPECT_LT(brows[3].get<int>(), mouth[3].get<int>()) << e["emotion"] << ": the brows sit above the mouth";
    EXPECT_GT(mouth[2].get<int>() - mouth[0].get<int>(), 20) << e["emotion"];
    EXPECT_GT(brows[2].get<int>() - brows[0].get<int>(), 40) << e["emotion"];
    // the lips are red: a good part of the mouth box is lip
    const cv::Mat img = cv::imread((*out_ / e["image"].get<std::string>()).string());
    const cv::Rect box(mouth[0].get<int>(), mouth[1].get<int>(), mouth[2].get<int>() - mouth[0].get<int>(),
                       mouth[3].get<int>() - mouth[1].get<int>());
    cv::Mat red;
    cv::inRange(img(box), cv::Scalar(0, 0, 140), cv::Scalar(90, 90, 255), red);
    EXPECT_GT(cv::countNonZero(red), 0.05 * box.area()) << e["emotion"] << ": no lips in the mouth box";
  }
}

TEST_F(GalleryTest, EveryPairDiffersInTheMouthAndInTheBrows) {
  const auto& expressions = (*index_)["expressions"];
  std::map<std::string, double> smallest;
  for (std::size_t a = 0; a < expressions.size(); ++a) {
    for (std::size_t b = a + 1; b < expressions.size(); ++b) {
      const std::string pair =
          expressions[a]["emotion"].get<std::string>() + "/" + expressions[b]["emotion"].get<std::string>();
      const double mouth =
          MeanAbsDiff(Region(expressions[a], "mouth_px", {96, 64}), Region(expressions[b], "mouth_px", {96, 64}));
      const double brows =
          MeanAbsDiff(Region(expressions[a], "brows_px", {128, 32}), Region(expressions[b], "brows_px", {128, 32}));
      std::printf("%-18s mouth %5.1f  brows %5.1f\n", pair.c_str(), mouth, brows);
      EXPECT_GT(mouth, 8.0) << pair << ": the mouths look alike";
      EXPECT_GT(brows, 8.0) << pair << ": the brows look alike";
    }
  }
}

}  // namespace
