#pragma once
// The face detectors by name (face.detector, face.camera_detector): each registers one factory
// in face_finder_registry.cc, and Perception makes one finder per eye from the config's.

#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "perception/perception_config.h"

namespace mexi {

class FaceFinder;

/// One detector: its kind, its name in the config, and how to make it.
struct FaceFinderRegistration {
  FaceDetectorKind kind;
  std::string_view name;
  /// @throws InputError when the detector's model or cascade cannot be read.
  std::unique_ptr<FaceFinder> (*make)(const FaceConfig& config);
};

/// Every detector, in the order the config's messages name them.
std::span<const FaceFinderRegistration> FaceFinderRegistry();

/// The registration of `kind`, or of `name`; null where there is none.
const FaceFinderRegistration* FindFaceFinder(FaceDetectorKind kind);
const FaceFinderRegistration* FindFaceFinder(std::string_view name);

/// The detectors' names, in the registry's order (a command's choices).
std::vector<std::string> FaceFinderNames();

/// The finder of config.detector. @throws InputError as its factory does.
std::unique_ptr<FaceFinder> MakeFaceFinder(const FaceConfig& config);

}  // namespace mexi
