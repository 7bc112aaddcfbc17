#include "perception/photo_annotations.h"

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "common/input_error.h"
#include "perception/test_util.h"

namespace mexi {
namespace {

std::string Write(const std::string& name, const std::string& text) {
  const std::filesystem::path p = std::filesystem::temp_directory_path() / name;
  std::ofstream(p) << text;
  return p.string();
}

// the line of the error a photographs file gives, -1 when none
int ErrorLine(const std::string& text, std::string* message = nullptr) {
  try {
    LoadAnnotatedPhotos(Write("photo_annotations_bad.yaml", text));
  } catch (const InputError& e) {
    if (message) *message = e.what();
    return e.line();
  }
  return -1;
}

TEST(PhotoAnnotationsTest, TheShippedSetLoads) {
  const auto photos = LoadAnnotatedPhotos(test::SourcePath("tests/data/photos.yaml"));
  ASSERT_GE(photos.size(), 40u);
  EXPECT_EQ(photos[0].file, "/usr/lib/python3/dist-packages/skimage/data/astronaut.png");
  ASSERT_EQ(photos[0].faces.size(), 1u);
  EXPECT_EQ(photos[0].faces[0].box, cv::Rect(178, 70, 90, 115));
  EXPECT_TRUE(photos[0].Shows(PerceptType::kFace));
  EXPECT_FALSE(photos[0].Shows(PerceptType::kTux));
}

TEST(PhotoAnnotationsTest, AFaceIsFoundByADetectionCentredInItsBox) {
  AnnotatedPhoto photo;
  photo.faces = {{cv::Rect(100, 100, 50, 60)}, {cv::Rect(300, 100, 30, 36), true}, {cv::Rect(10, 10, 39, 50)}};
  // on the first face, off every face, and one centred on the grey face
  const PhotoScore s = ScoreFaces(photo, {{110, 110, 30, 30}, {200, 200, 40, 40}, {300, 100, 30, 30}});
  EXPECT_EQ(s.hits, (std::vector<int>{1, 1, 0}));
  ASSERT_EQ(s.off.size(), 1u);
  EXPECT_EQ(s.off[0], cv::Rect2d(200, 200, 40, 40));
  PhotoTally tally;
  tally.Add(photo, s);
  EXPECT_EQ(tally.counted, 1) << "only colour faces of 40 px and more count";
  EXPECT_EQ(tally.found, 1);
  EXPECT_EQ(tally.false_faces, 1);
}

TEST(PhotoAnnotationsTest, KeysForPeopleAreAllowedAndTheRestRefused) {
  std::string msg;
  EXPECT_EQ(ErrorLine("photos:\n  - {file: a.jpg, package: lfw, objects: [face], note: x,"
                      " faces: [{box: [1, 2, 3, 4], grey: true, note: y}], known_false: 2}\n"),
            -1);
  const auto photos = LoadAnnotatedPhotos(Write("photo_annotations_ok.yaml",
                                                "photos:\n  - {file: a.jpg, objects: [face, toy], template_false: 3,"
                                                " faces: [{box: [1, 2, 3, 4], template_missed: true}]}\n"));
  ASSERT_EQ(photos.size(), 1u);
  EXPECT_EQ(photos[0].objects.size(), 2u);
  EXPECT_EQ(photos[0].template_false, 3);
  ASSERT_EQ(photos[0].faces.size(), 1u);
  EXPECT_EQ(photos[0].faces[0].box, cv::Rect(1, 2, 3, 4));
  EXPECT_TRUE(photos[0].faces[0].template_missed);
  EXPECT_FALSE(photos[0].faces[0].grey);
  EXPECT_EQ(ErrorLine("photos:\n  - {file: a.jpg, objects: [face], nope: 1}\n", &msg), 2);
  EXPECT_NE(msg.find("photo: unknown field 'nope' (expected one of: file, package, objects, faces, known_false, "
                     "template_false, note)"),
            std::string::npos)
      << msg;
  EXPECT_EQ(
      ErrorLine("photos:\n  - file: a.jpg\n    objects: [face]\n    faces:\n      - {box: [1, 2, 3, 4], nope: 1}\n",
                &msg),
      5);
  EXPECT_NE(msg.find("face: unknown field 'nope' (expected one of: box, grey, missed, template_missed, note)"),
            std::string::npos)
      << msg;
  EXPECT_EQ(ErrorLine("photos:\n  - {objects: [face]}\n", &msg), 2);
  EXPECT_NE(msg.find("photo: missing field 'file'"), std::string::npos) << msg;
}

TEST(PhotoAnnotationsTest, BadFilesNameTheLine) {
  std::string msg;
  EXPECT_EQ(ErrorLine("photos:\n  - {file: a.png, objects: [face], faces: [{box: [1, 2, 3]}]}\n"), 2);
  EXPECT_EQ(ErrorLine("photos:\n  - file: a.png\n    objects: [dog]\n", &msg), 3);
  EXPECT_NE(msg.find("dog"), std::string::npos) << msg;
  EXPECT_EQ(ErrorLine("photos:\n  - file: a.png\n    objects: []\n    colour: true\n"), 4);
  EXPECT_EQ(ErrorLine("photos:\n  - objects: []\n"), 2);
  EXPECT_EQ(ErrorLine("photos:\n  - {file: a.png, objects: [face], faces: [{box: [1, 2, 0, 5]}]}\n"), 2);
  EXPECT_EQ(ErrorLine("pictures: []\n"), 1);
  EXPECT_EQ(ErrorLine("photos:\n  - {file: a.png, objects: []}\n"), -1);
}

TEST(PhotoAnnotationsTest, ARelativePhotographIsFoundBesideTheFile) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "photo_annotations_dir";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "set.yaml") << "photos:\n  - {file: a.png, objects: []}\n  - {file: /abs/b.png, objects: []}\n";
  const auto photos = LoadAnnotatedPhotos((dir / "set.yaml").string());
  ASSERT_EQ(photos.size(), 2u);
  EXPECT_EQ(photos[0].file, (dir / "a.png").string());
  EXPECT_EQ(photos[1].file, "/abs/b.png");
}

}  // namespace
}  // namespace mexi
