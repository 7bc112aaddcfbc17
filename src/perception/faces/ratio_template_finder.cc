#include "perception/faces/ratio_template_finder.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

#include <opencv2/imgproc.hpp>

namespace mexi {

RatioTemplateFinder::RatioTemplateFinder(const FaceConfig& config) : judge_(config), template_(config.ratio_template) {}

void RatioTemplateFinder::Find(const cv::Mat& bgr, const std::vector<Region>& regions, int skin_id, double focal_px,
                               std::vector<FaceCandidate>* candidates) {
  Look(bgr, regions, skin_id, focal_px, candidates);
  judge_.DropDuplicates(candidates);
}

void RatioTemplateFinder::Look(const cv::Mat& bgr, const std::vector<Region>& regions, int skin_id, double focal_px,
                               std::vector<FaceCandidate>* candidates) {
  candidates->clear();
  for (int i = 0; i < static_cast<int>(regions.size()); ++i) {
    if (regions[i].color == skin_id) candidates->push_back(LookAt(bgr, regions[i], i, focal_px));
  }
}

FaceCandidate RatioTemplateFinder::LookAt(const cv::Mat& bgr, const Region& r, int index, double focal_px) {
  FaceCandidate c;
  c.region_index = index;
  c.region_box = r.box();
  c.verdict = judge_.Screen(r, bgr.size());
  if (c.verdict == CandidateVerdict::kFace) {
    const double min_score = judge_.TouchesEdge(r, bgr.size()) ? config().candidate.close_up_accept_score : 0.0;
    Match(bgr, r, min_score, focal_px, &c);
    judge_.Judge(r, bgr.size(), focal_px, &c);
  }
  return c;
}

TemplateMatch RatioTemplateFinder::SearchGrey(const cv::Mat& grey, const cv::Rect& roi, double min_width_px) {
  const double percentile = config().ratio_template.black_level_percentile;
  if (percentile <= 0) {
    template_.SetImage(grey);
  } else {
    cv::Mat& levelled = grey_.Resize(grey.size(), CV_8UC1);
    grey.copyTo(levelled);
    SubtractBlackLevel(percentile, &levelled);
    template_.SetImage(levelled);
  }
  return template_.Search(roi, min_width_px);
}

void RatioTemplateFinder::Match(const cv::Mat& bgr, const Region& r, double min_score, double focal_px,
                                FaceCandidate* c) {
  const Scan scan = PlanScan(r, bgr.size(), min_score, focal_px);
  c->search_roi = scan.roi;
  const RatioTemplateConfig& t = config().ratio_template;
  const cv::Size image = Prepare(bgr, scan, t.black_level_percentile);
  c->match = Search(r, scan, image, 0.0, t.accept_score);
  LookAgain(bgr, r, scan, image, &c->match);
  c->match.x_px = c->match.x_px / scan.scale + scan.roi.x;
  c->match.y_px = c->match.y_px / scan.scale + scan.roi.y;
  c->match.cell_px /= scan.scale;
}

RatioTemplateFinder::Scan RatioTemplateFinder::PlanScan(const Region& r, const cv::Size& image, double min_score,
                                                        double focal_px) const {
  const auto& cc = config().candidate;
  const auto& t = config().ratio_template;
  Scan s;
  s.min_score = min_score;
  // cut out the bbox grown by the slack; the integral image covers only that
  s.roi = FaceJudge::GrownBox(r, cc.slack, image);
  // far faces are a few pixels wide: scale the cut-out up so template cells stay >= 1 px
  s.scale = std::max(1.0, static_cast<double>(cc.upsample_to_px) / r.width_px());
  // a window too narrow for a face within max_distance_m is not searched: on a small face a
  // tiny window in a corner would outscore the face and then be refused as too far
  const double far_width = judge_.FarthestWindowPx(r, image, focal_px) * s.scale;
  s.min_width_px = std::max({t.min_window_fraction * r.width_px() * s.scale, t.min_cell_px * kTemplateCols, far_width});
  s.max_width_px = std::max(t.max_window_fraction * r.width_px() * s.scale, s.min_width_px);
  return s;
}

cv::Size RatioTemplateFinder::Prepare(const cv::Mat& bgr, const Scan& scan, double percentile) {
  cv::Mat& grey = grey_.Resize(scan.roi.size(), CV_8UC1);
  cv::cvtColor(bgr(scan.roi), grey, cv::COLOR_BGR2GRAY);
  SubtractBlackLevel(percentile, &grey);
  const cv::Mat* image = &grey;
  const double k = scan.scale;
  if (k > 1.0) {
    // the size cv::resize gives for scale k (it keeps a destination of that size)
    cv::Mat& scaled =
        scaled_.Resize(cv::Size(cv::saturate_cast<int>(grey.cols * k), cv::saturate_cast<int>(grey.rows * k)), CV_8UC1);
    cv::resize(grey, scaled, cv::Size(), k, k, cv::INTER_LINEAR);
    image = &scaled;
  }
  template_.SetImage(*image);
  return image->size();
}

TemplateMatch RatioTemplateFinder::Search(const Region& r, const Scan& scan, const cv::Size& image, double above,
                                          double accept_score) const {
  // the region's bbox in cut-out (scaled) pixels, grown upwards by `above` of its height
  const double k = scan.scale;
  const double up = above * r.height_px();
  const cv::Rect inside(static_cast<int>(std::lround((r.x_min - scan.roi.x) * k)),
                        static_cast<int>(std::lround((r.y_min - up - scan.roi.y) * k)),
                        static_cast<int>(std::lround(r.width_px() * k)),
                        static_cast<int>(std::lround((r.height_px() + up) * k)));
  TemplateMatch m = template_.Search(cv::Rect(0, 0, image.width, image.height), scan.min_width_px, &inside,
                                     config().candidate.min_window_inside, scan.max_width_px);
  m.accepted = m.score >= std::max(accept_score, scan.min_score);
  return m;
}

void RatioTemplateFinder::LookAgain(const cv::Mat& bgr, const Region& r, const Scan& scan, const cv::Size& image,
                                    TemplateMatch* m) {
  const RatioTemplateConfig& t = config().ratio_template;
  const double first_look_score = m->score;
  // a face whose forehead lies above its skin region (hair over it, a print cropped at the
  // brows): once more with the region grown upwards, under a stricter score
  if (!m->accepted && t.above_fraction > 0) {
    const TemplateMatch taller = Search(r, scan, image, t.above_fraction, t.above_accept_score);
    if (taller.accepted) *m = taller;
  }
  // a small face the blur has washed out, which the first look nearly took: once more with its
  // black level taken off (clutter that levelling lifts from far below is not rescued), and
  // then grown upwards as well, under the taller look's score
  if (!m->accepted && t.small_black_level_percentile > 0 && r.width_px() < t.small_below_px &&
      first_look_score >= t.small_first_look_score) {
    const cv::Size levelled_image = Prepare(bgr, scan, t.small_black_level_percentile);
    TemplateMatch levelled = Search(r, scan, levelled_image, 0.0, t.small_accept_score);
    if (!levelled.accepted && t.above_fraction > 0) {
      levelled = Search(r, scan, levelled_image, t.above_fraction, t.above_accept_score);
    }
    if (levelled.accepted) *m = levelled;
  }
}

// light scattered over the whole cut-out (the scene's ambient, a camera's flare) adds to bright
// and dark alike and pulls every ratio towards 1; the darkest pixels (hair, pupils, the
// background) show how much was added
void RatioTemplateFinder::SubtractBlackLevel(double percentile, cv::Mat* grey) {
  if (percentile <= 0 || grey->empty()) return;
  std::array<int, 256> histogram{};
  for (int y = 0; y < grey->rows; ++y) {
    const std::uint8_t* row = grey->ptr<std::uint8_t>(y);
    for (int x = 0; x < grey->cols; ++x) ++histogram[row[x]];
  }
  const double below = percentile / 100.0 * grey->total();
  int level = 0;
  for (double seen = histogram[0]; level < 255 && seen <= below; seen += histogram[++level]) {
  }
  if (level == 0) return;
  for (int y = 0; y < grey->rows; ++y) {
    std::uint8_t* row = grey->ptr<std::uint8_t>(y);
    for (int x = 0; x < grey->cols; ++x) row[x] = row[x] > level ? static_cast<std::uint8_t>(row[x] - level) : 0;
  }
}

}  // namespace mexi
