// The face protocol's summaries and targets, on rows made up here: what `mexi eval-perception
// --faces` prints and judges, without running a scene.

#include "evaluation/face_protocol_summary.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <string>

namespace mexi {
namespace {

// a row whose faces were found `hits` of `expected` times, Haar `haar_hits` of them, every
// detection correct unless `false_detections` say otherwise
FaceProtocolRow Row(int face, bool tuned, int hits, int haar_hits, int false_detections = 0) {
  FaceProtocolRow row;
  row.face = face;
  row.tuned = tuned;
  row.ours.expected = row.haar.expected = row.blazeface.expected = 100;
  row.ours.hits = hits;
  row.haar.hits = haar_hits;
  row.ours.detections = hits + false_detections;
  row.ours.correct = hits;
  row.ours.distance_rel_errors = {0.05, 0.02, 0.04};
  return row;
}

TEST(FaceProtocolSummaryTest, AHalfHasItsMeanWorstFaceAndPrecision) {
  const FaceProtocolRow a = Row(3, true, 100, 90), b = Row(7, true, 92, 95, 8);
  const HalfSummary h = Summarise({&a, &b});
  EXPECT_EQ(h.faces, 2);
  EXPECT_DOUBLE_EQ(h.mean, 0.96);
  EXPECT_DOUBLE_EQ(h.worst, 0.92);
  EXPECT_EQ(h.worst_face, 7);
  EXPECT_EQ(h.below_haar, 1);  // face 7: 0.92 against Haar's 0.95
  EXPECT_DOUBLE_EQ(h.precision, 192.0 / 200.0);
  EXPECT_DOUBLE_EQ(h.distance_error, 0.04);
}

TEST(FaceProtocolSummaryTest, TheTargetsFailOnTheWorstFaceThePrecisionAndHaar) {
  const FaceProtocolRow good = Row(1, true, 99, 90), worse = Row(2, true, 89, 80);
  EXPECT_TRUE(TargetsMet(Summarise({&good})));
  EXPECT_FALSE(TargetsMet(Summarise({&good, &worse})));  // face 2 below 0.90
  const FaceProtocolRow noisy = Row(1, true, 99, 90, 5);
  EXPECT_FALSE(TargetsMet(Summarise({&noisy})));  // precision 0.952
  const FaceProtocolRow below = Row(1, true, 99, 100);
  EXPECT_FALSE(TargetsMet(Summarise({&below})));  // Haar found more
  EXPECT_FALSE(TargetsMet(Summarise({})));        // no faces: nothing shown
}

TEST(FaceProtocolSummaryTest, HalvesAreSplitByTuningAndRankedWorstFirst) {
  FaceProtocolResult r;
  r.rows = {Row(0, true, 100, 90), Row(50, false, 95, 90), Row(51, false, 91, 90), Row(1, true, 91, 80)};
  const FaceHalves h = SummariseHalves(r);
  EXPECT_EQ(h.tuned.faces, 2);
  EXPECT_EQ(h.held.faces, 2);
  EXPECT_EQ(h.all.faces, 4);
  EXPECT_FALSE(h.met());  // mean 0.93 in the held-out half
  const auto worst = WorstFaces(r, 2);
  ASSERT_EQ(worst.size(), 2u);
  EXPECT_EQ(worst[0]->face, 1);  // ties by face number
  EXPECT_EQ(worst[1]->face, 51);
  const nlohmann::json j = FaceProtocolJson(r, FaceProtocolOptions{}, h);
  EXPECT_EQ(j["held_out"]["faces"], 2);
  EXPECT_EQ(j["worst_five"].size(), 4u);
  EXPECT_EQ(j["targets_met"], false);
}

TEST(FaceProtocolSummaryTest, TheTablePrintsEveryFaceAndTheVerdict) {
  FaceProtocolResult r;
  r.rows = {Row(4, true, 100, 90), Row(60, false, 99, 90)};
  std::FILE* out = std::tmpfile();
  ASSERT_NE(out, nullptr);
  PrintFaceProtocol(out, r, SummariseHalves(r));
  std::rewind(out);
  std::string text(4096, '\0');
  text.resize(std::fread(text.data(), 1, text.size(), out));
  std::fclose(out);
  EXPECT_NE(text.find("face   4 T recall 1.000"), std::string::npos) << text;
  EXPECT_NE(text.find("face  60 H recall 0.990"), std::string::npos) << text;
  EXPECT_NE(text.find("targets met"), std::string::npos) << text;
}

}  // namespace
}  // namespace mexi
