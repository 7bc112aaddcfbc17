#include "evaluation/face_protocol_summary.h"

#include <fmt/format.h>

#include <algorithm>
#include <string>

#include "perception/faces/blazeface_detector.h"

namespace mexi {

namespace {
void PrintHalf(std::FILE* out, const char* label, const HalfSummary& h) {
  std::fprintf(out,
               "  %-10s %3d faces  mean %.3f  worst %.3f (face %d)  precision %.4f  Haar mean %.3f  "
               "BlazeFace mean %.3f  below Haar %d  distance error %.1f %%\n",
               label, h.faces, h.mean, h.worst, h.worst_face, h.precision, h.haar_mean, h.blaze_mean, h.below_haar,
               100 * h.distance_error);
  std::string by_d;
  for (double e : h.distance_error_by_distance) by_d += fmt::format(" {:.1f}", 100 * e);
  std::fprintf(out, "  %-10s distance error by distance (%%):%s\n", "", by_d.c_str());
}
}  // namespace

HalfSummary Summarise(const std::vector<const FaceProtocolRow*>& rows) {
  HalfSummary h;
  DetectionCounts all;
  std::vector<DetectionCounts> by_distance;
  for (const FaceProtocolRow* r : rows) {
    by_distance.resize(std::max(by_distance.size(), r->ours_by_distance.size()));
    for (std::size_t d = 0; d < r->ours_by_distance.size(); ++d) {
      const auto& errors = r->ours_by_distance[d].distance_rel_errors;
      by_distance[d].distance_rel_errors.insert(by_distance[d].distance_rel_errors.end(), errors.begin(), errors.end());
    }
    h.mean += r->ours.recall();
    h.haar_mean += r->haar.recall();
    h.blaze_mean += r->blazeface.recall();
    if (r->ours.recall() < h.worst) {
      h.worst = r->ours.recall();
      h.worst_face = r->face;
    }
    h.below_haar += r->ours.recall() < r->haar.recall() ? 1 : 0;
    all.detections += r->ours.detections;
    all.correct += r->ours.correct;
    all.distance_rel_errors.insert(all.distance_rel_errors.end(), r->ours.distance_rel_errors.begin(),
                                   r->ours.distance_rel_errors.end());
  }
  h.faces = static_cast<int>(rows.size());
  if (h.faces > 0) {
    h.mean /= h.faces;
    h.haar_mean /= h.faces;
    h.blaze_mean /= h.faces;
  }
  h.precision = all.precision();
  h.distance_error = all.median_distance_rel_error();
  for (const DetectionCounts& d : by_distance) h.distance_error_by_distance.push_back(d.median_distance_rel_error());
  return h;
}

nlohmann::json HalfJson(const HalfSummary& h) {
  return {{"faces", h.faces},
          {"mean_recall", h.mean},
          {"worst_recall", h.worst},
          {"worst_face", h.worst_face},
          {"precision", h.precision},
          {"haar_mean_recall", h.haar_mean},
          {"blazeface_mean_recall", h.blaze_mean},
          {"faces_below_haar", h.below_haar},
          {"median_distance_rel_error", h.distance_error},
          {"median_distance_rel_error_by_distance", h.distance_error_by_distance}};
}

// the face protocol's targets (docs/perception.md, "The face protocol"): per face >= 0.90, mean
// >= 0.98, precision >= 0.99, no face below Haar; the distance within 15 % median
bool TargetsMet(const HalfSummary& h) {
  return h.faces > 0 && h.worst >= 0.90 && h.mean >= 0.98 && h.precision >= 0.99 && h.below_haar == 0 &&
         h.distance_error <= 0.15;
}

std::vector<const FaceProtocolRow*> WorstFaces(const FaceProtocolResult& r, std::size_t n) {
  std::vector<const FaceProtocolRow*> worst;
  for (const auto& row : r.rows) worst.push_back(&row);
  std::sort(worst.begin(), worst.end(), [](const FaceProtocolRow* x, const FaceProtocolRow* y) {
    return x->ours.recall() != y->ours.recall() ? x->ours.recall() < y->ours.recall() : x->face < y->face;
  });
  worst.resize(std::min(n, worst.size()));
  return worst;
}

nlohmann::json FaceRowJson(const FaceProtocolRow& row, const FaceProtocolOptions& o) {
  nlohmann::json f = {{"face", row.face},
                      {"tuned", row.tuned},
                      {"recall", row.ours.recall()},
                      {"haar_recall", row.haar.recall()},
                      {"blazeface_recall", row.blazeface.recall()},
                      {"expected", row.ours.expected},
                      {"detections", row.ours.detections},
                      {"correct", row.ours.correct}};
  const char* names[2][2] = {{"centred_standing", "centred_walking"}, {"border_standing", "border_walking"}};
  for (int p = 0; p < 2; ++p) {
    for (int m = 0; m < 2; ++m) f[names[p][m]] = row.ours_by[p][m].recall();
  }
  for (std::size_t d = 0; d < row.ours_by_distance.size(); ++d) {
    f["by_distance"].push_back({{"distance_m", o.distances_m[d]}, {"recall", row.ours_by_distance[d].recall()}});
  }
  return f;
}

FaceHalves SummariseHalves(const FaceProtocolResult& r) {
  std::vector<const FaceProtocolRow*> tuned, held, all;
  for (const auto& row : r.rows) {
    all.push_back(&row);
    (row.tuned ? tuned : held).push_back(&row);
  }
  return {Summarise(tuned), Summarise(held), Summarise(all)};
}

nlohmann::json FaceProtocolJson(const FaceProtocolResult& r, const FaceProtocolOptions& o, const FaceHalves& h) {
  nlohmann::json j;
  j["frames"] = r.frames;
  j["wall_s"] = r.wall_s;
  j["ours_ms_per_tick"] = r.ours_ms;
  j["haar_ms_per_image"] = r.haar_ms;
  j["blazeface_ms_per_image"] = r.blazeface ? nlohmann::json(r.blazeface_ms) : nlohmann::json(nullptr);
  if (!r.blazeface) j["blazeface_note"] = std::string("skipped: no model at ") + kBlazeFaceModelRelPath;
  j["tuned"] = HalfJson(h.tuned);
  j["held_out"] = HalfJson(h.held);
  j["all"] = HalfJson(h.all);
  for (const auto* w : WorstFaces(r, 5)) j["worst_five"].push_back({{"face", w->face}, {"recall", w->ours.recall()}});
  for (const auto& row : r.rows) j["faces"].push_back(FaceRowJson(row, o));
  j["targets_met"] = h.met();
  return j;
}

void PrintFaceProtocol(std::FILE* out, const FaceProtocolResult& r, const FaceHalves& h) {
  std::fprintf(out,
               "face protocol: %zu faces, %d ticks (2 eye images each), %.1f s wall; ours %.2f ms/tick, "
               "Haar %.2f ms/image, BlazeFace %.2f ms/image%s\n",
               r.rows.size(), r.frames, r.wall_s, r.ours_ms, r.haar_ms, r.blazeface_ms,
               r.blazeface ? "" : " (skipped: no model; tools/setup.sh fetches it)");
  for (const auto& row : r.rows) {
    std::string by_d;
    for (const auto& d : row.ours_by_distance) by_d += fmt::format(" {:.2f}", d.recall());
    std::fprintf(out,
                 "    face %3d %s recall %.3f  Haar %.3f  BlazeFace %.3f  (c/s %.2f c/w %.2f b/s %.2f b/w %.2f; by "
                 "distance%s)  precision %.3f\n",
                 row.face, row.tuned ? "T" : "H", row.ours.recall(), row.haar.recall(), row.blazeface.recall(),
                 row.ours_by[0][0].recall(), row.ours_by[0][1].recall(), row.ours_by[1][0].recall(),
                 row.ours_by[1][1].recall(), by_d.c_str(), row.ours.precision());
  }
  PrintHalf(out, "tuned", h.tuned);
  PrintHalf(out, "held-out", h.held);
  PrintHalf(out, "all", h.all);
  std::fprintf(out, "  worst five:");
  for (const auto* w : WorstFaces(r, 5)) std::fprintf(out, " %d (%.3f)", w->face, w->ours.recall());
  std::fprintf(out, "\n  targets %s\n", h.met() ? "met" : "NOT met");
}

}  // namespace mexi
