#pragma once
// The paper's face detector (face.detector ratio_template): skin regions that pass the shape
// checks are candidates; the ratio template searches the cut-out around each (bbox + slack) at
// several scales; the window width gives the distance.

#include <vector>

#include <opencv2/core.hpp>

#include "perception/color_segmenter.h"
#include "perception/faces/face_finder.h"
#include "perception/faces/face_judge.h"
#include "perception/growing_image.h"
#include "perception/perception_config.h"
#include "perception/faces/ratio_template.h"

namespace mexi {

class RatioTemplateFinder : public FaceFinder {
 public:
  explicit RatioTemplateFinder(const FaceConfig& config);

  /// Look, then the duplicates dropped.
  void Find(const cv::Mat& bgr, const std::vector<Region>& regions, int skin_id, double focal_px,
            std::vector<FaceCandidate>* candidates) override;

  /// Each skin region screened, searched where it may be a face, and judged; duplicates kept,
  /// for a wrapper may move the windows first.
  void Look(const cv::Mat& bgr, const std::vector<Region>& regions, int skin_id, double focal_px,
            std::vector<FaceCandidate>* candidates);

  /// The best window over region r's cut-out (image coordinates) into c->match and where it
  /// was searched into c->search_roi; every look accepts at min_score at least. Not judged.
  void Match(const cv::Mat& bgr, const Region& r, double min_score, double focal_px, FaceCandidate* c);

  /// Searches a grey image inside `roi` (no skin step): the best template window.
  TemplateMatch SearchGrey(const cv::Mat& grey, const cv::Rect& roi, double min_width_px);

  /// Subtracts the grey level below which `percentile` % of the pixels lie (0: nothing).
  static void SubtractBlackLevel(double percentile, cv::Mat* grey);

 private:
  // where and how one region's cut-out is searched
  struct Scan {
    cv::Rect roi;             // the cut-out, image pixels
    double scale = 1;         // cut-out pixels per image pixel
    double min_width_px = 0;  // the window widths searched, cut-out pixels
    double max_width_px = 0;
    double min_score = 0;  // every look accepts at this at least
  };

  // the paper's detector on skin region `index`: screened, searched by the ratio template
  FaceCandidate LookAt(const cv::Mat& bgr, const Region& r, int index, double focal_px);
  Scan PlanScan(const Region& r, const cv::Size& image, double min_score, double focal_px) const;
  // the cut-out in grey, `percentile` of it taken off, scaled: the template's image; its size
  cv::Size Prepare(const cv::Mat& bgr, const Scan& scan, double percentile);
  // the best window on the prepared image, the region's box grown upwards by `above` of its height
  TemplateMatch Search(const Region& r, const Scan& scan, const cv::Size& image, double above,
                       double accept_score) const;
  // the looks after the first: the forehead above the skin, a small face washed out
  void LookAgain(const cv::Mat& bgr, const Region& r, const Scan& scan, const cv::Size& image, TemplateMatch* m);

  const FaceConfig& config() const { return judge_.config(); }

  FaceJudge judge_;
  RatioTemplate template_;
  GrowingImage grey_, scaled_;  // the cut-out, and scaled up
};

}  // namespace mexi
