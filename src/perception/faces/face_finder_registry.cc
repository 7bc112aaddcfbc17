#include "perception/faces/face_finder_registry.h"

#include <algorithm>
#include <array>
#include <memory>
#include <utility>

#include "common/input_error.h"
#include "perception/faces/blazeface_finder.h"
#include "perception/faces/face_finder.h"
#include "perception/faces/ratio_template_finder.h"
#include "perception/faces/skin_haar_finder.h"
#include "perception/faces/skin_hog_finder.h"
#include "perception/faces/verified_face_finder.h"

namespace mexi {

namespace {

template <typename Finder>
std::unique_ptr<FaceFinder> MakeFinder(const FaceConfig& config) {
  return std::make_unique<Finder>(config);
}

// the template's windows are verified where face.verifier names a model
std::unique_ptr<FaceFinder> MakeRatioTemplateFinder(const FaceConfig& config) {
  auto finder = std::make_unique<RatioTemplateFinder>(config);
  if (config.verifier.model.empty()) return finder;
  return std::make_unique<VerifiedFaceFinder>(std::move(finder), config);
}

// one registration per detector, in the order the config's messages name them
constexpr std::array kFaceFinders = {
    FaceFinderRegistration{FaceDetectorKind::kRatioTemplate, "ratio_template", &MakeRatioTemplateFinder},
    FaceFinderRegistration{FaceDetectorKind::kSkinHaar, "skin_haar", &MakeFinder<SkinHaarFinder>},
    FaceFinderRegistration{FaceDetectorKind::kSkinHog, "skin_hog", &MakeFinder<SkinHogFinder>},
    FaceFinderRegistration{FaceDetectorKind::kBlazeFace, "blazeface", &MakeFinder<BlazeFaceFinder>},
};

template <typename Pred>
const FaceFinderRegistration* FindRegistration(Pred pred) {
  const auto it = std::find_if(kFaceFinders.begin(), kFaceFinders.end(), pred);
  return it == kFaceFinders.end() ? nullptr : &*it;
}

}  // namespace

std::span<const FaceFinderRegistration> FaceFinderRegistry() { return kFaceFinders; }

const FaceFinderRegistration* FindFaceFinder(FaceDetectorKind kind) {
  return FindRegistration([kind](const FaceFinderRegistration& f) { return f.kind == kind; });
}

const FaceFinderRegistration* FindFaceFinder(std::string_view name) {
  return FindRegistration([name](const FaceFinderRegistration& f) { return f.name == name; });
}

std::vector<std::string> FaceFinderNames() {
  std::vector<std::string> names;
  for (const FaceFinderRegistration& f : kFaceFinders) names.emplace_back(f.name);
  return names;
}

std::unique_ptr<FaceFinder> MakeFaceFinder(const FaceConfig& config) {
  const FaceFinderRegistration* f = FindFaceFinder(config.detector);
  if (f == nullptr) throw InputError("perception config", 0, "face.detector: no such detector is registered");
  return f->make(config);
}

}  // namespace mexi
