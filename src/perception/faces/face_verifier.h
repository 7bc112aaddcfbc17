#pragma once
// A second opinion on a ratio-template window: a linear classifier over the HOG of the face
// around it, trained offline by tools/train_face_verifier.py on the tuned part of the face
// sets (docs/perception.md, section 2.6). The template finds where a face may be; this says
// whether the grey there has a face's edges (letters and cardboard satisfy the template's
// brightness relations but not the shape of brows, eyes, nose and mouth).

#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/objdetect.hpp>

namespace mexi {

/// The shipped model, relative to the project's root (the config's verifier.model names it).
inline constexpr const char* kFaceVerifierModelRelPath = "config/face_verifier.yaml";

/// The classifier as the training tool writes it (config/face_verifier.yaml).
struct FaceVerifierModel {
  // the crop: a square side_fraction times the window's width, centred on the window's
  // centre column and centre_y of its height down, scaled to size_px
  double side_fraction = 1.2;
  double centre_y = 0.55;
  int size_px = 32;
  // cv::HOGDescriptor over the crop
  int block_px = 16;
  int stride_px = 8;
  int cell_px = 8;
  int bins = 9;
  std::vector<float> weights;  // one per HOG feature
  double bias = 0;
};

/// Reads a model file; a missing or malformed one is an InputError naming file and line.
FaceVerifierModel LoadFaceVerifierModel(const std::string& path);

class FaceVerifier {
 public:
  /// @throws InputError when the weights do not fit the HOG the model describes.
  FaceVerifier(FaceVerifierModel model, const std::string& path);

  /// The classifier's margin on the face around `window` (image pixels): > 0 is face-like.
  double Score(const cv::Mat& bgr, const cv::Rect2d& window);

  /// The best-scoring window near `window`: shifted by up to half its width sideways, a whole
  /// width up and a third down, in sixths, 0.8-1.3 times as wide (a template window on a face's
  /// mouth and chin or neck, or half off it, moves onto the face). Returns the score, fills *best.
  double BestNearby(const cv::Mat& bgr, const cv::Rect2d& window, cv::Rect2d* best);

 private:
  // the crop's square in image pixels (it may reach past the image: the edge is repeated)
  cv::Rect CropRect(const cv::Rect2d& window) const;

  FaceVerifierModel model_;
  cv::HOGDescriptor hog_;
  cv::Mat patch_, grey_, scaled_;
  std::vector<float> features_;
};

}  // namespace mexi
