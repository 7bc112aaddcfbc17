#pragma once
// What face.detector skin_haar and skin_hog share: each skin region big enough searched by a
// face detector over its box grown by the slack; a face is a candidate of each region whose box
// holds its centre, its window as the template's would lie; a region without one is one
// rejected candidate.

#include <vector>

#include <opencv2/core.hpp>

#include "perception/color_segmenter.h"
#include "perception/faces/face_finder.h"
#include "perception/faces/face_judge.h"
#include "perception/perception_config.h"

namespace mexi {

class SkinSearchFinder : public FaceFinder {
 public:
  /// How a detector's boxes are searched and read.
  struct Style {
    bool merge_overlapping_boxes = false;  // overlapping search boxes searched once, as their union
    double window_top = 0;                 // the window's top lies this share of a face box's width below its top
  };

  void Find(const cv::Mat& bgr, const std::vector<Region>& regions, int skin_id, double focal_px,
            std::vector<FaceCandidate>* candidates) final;

 protected:
  SkinSearchFinder(const FaceConfig& config, const SkinSearchConfig& search, Style style);

 private:
  // the image that DetectIn searches
  virtual void SetImage(const cv::Mat& bgr) = 0;
  // faces at least min_face_px wide within `box` of the image (image pixels), with their scores
  virtual void DetectIn(const cv::Rect& box, int min_face_px, std::vector<cv::Rect>* faces,
                        std::vector<double>* scores) = 0;

  struct SearchGroup {
    cv::Rect box;              // the union of its members' search boxes
    std::vector<int> members;  // into looked_
  };
  // one candidate per skin region, rejected until a face is found in it
  void LookAtRegions(const std::vector<Region>& regions, int skin_id, const cv::Size& image);
  // the search boxes of looked_ into groups_, overlapping ones together where the style merges
  void GroupSearchBoxes();
  // the faces found in group g, each a candidate of every member region that holds it
  void FindInGroup(const SearchGroup& g, const std::vector<Region>& regions, const cv::Size& image, double focal_px,
                   std::vector<FaceCandidate>* candidates);
  // the narrowest face looked for in region r
  int SmallestFacePx(const Region& r) const;
  static bool Holds(const Region& r, const cv::Rect& face);
  // region's candidate with the face `box` found in it, its window as the template's would lie
  FaceCandidate FaceOf(const FaceCandidate& region, const cv::Rect& box, double score, const Region& r,
                       const cv::Size& image, double focal_px) const;

  FaceJudge judge_;
  SkinSearchConfig search_;
  Style style_;
  std::vector<FaceCandidate> looked_;  // the skin regions
  std::vector<SearchGroup> groups_;
  std::vector<int> found_in_;          // per looked_: the faces found in it
  std::vector<cv::Rect> found_faces_;  // in one group
  std::vector<double> found_scores_;
};

}  // namespace mexi
