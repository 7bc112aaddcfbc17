#pragma once
// The face protocol's figures (`mexi eval-perception --faces`, docs/perception.md, "The face
// protocol"): each half of the faces (tuned on, held out, all) summarised, its targets judged,
// and the result as JSON or text.

#include <cstddef>
#include <cstdio>
#include <vector>

#include <nlohmann/json.hpp>

#include "evaluation/perception_eval.h"

namespace mexi {

struct HalfSummary {
  double mean = 0, worst = 1, precision = 1, haar_mean = 0, blaze_mean = 0, distance_error = 0;
  int worst_face = -1, below_haar = 0, faces = 0;
  std::vector<double> distance_error_by_distance;  // median, per protocol distance
};

/// One half's figures from its faces' rows.
HalfSummary Summarise(const std::vector<const FaceProtocolRow*>& rows);
nlohmann::json HalfJson(const HalfSummary& h);
/// Per face >= 0.90, mean >= 0.98, precision >= 0.99, no face below Haar, the distance within
/// 15 % median.
bool TargetsMet(const HalfSummary& h);

// the three halves: tuned, held out, all
struct FaceHalves {
  HalfSummary tuned, held, all;
  // every half that has faces (dlib's set has no tuned half)
  bool met() const {
    return all.faces > 0 && (tuned.faces == 0 || TargetsMet(tuned)) && (held.faces == 0 || TargetsMet(held));
  }
};

FaceHalves SummariseHalves(const FaceProtocolResult& r);
/// The protocol's faces ranked worst first (ties by face number): the first `n`.
std::vector<const FaceProtocolRow*> WorstFaces(const FaceProtocolResult& r, std::size_t n);
nlohmann::json FaceRowJson(const FaceProtocolRow& row, const FaceProtocolOptions& o);
nlohmann::json FaceProtocolJson(const FaceProtocolResult& r, const FaceProtocolOptions& o, const FaceHalves& h);
/// The table `mexi eval-perception --faces` prints: a line per face, each half, the worst five.
void PrintFaceProtocol(std::FILE* out, const FaceProtocolResult& r, const FaceHalves& h);

}  // namespace mexi
