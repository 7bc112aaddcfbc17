#include "perception/faces/face_finder.h"

namespace mexi {

std::string_view Name(CandidateVerdict verdict) {
  switch (verdict) {
    case CandidateVerdict::kTooSmall: return "too_small";
    case CandidateVerdict::kBadShape: return "bad_shape";
    case CandidateVerdict::kRejected: return "rejected";
    case CandidateVerdict::kFace: return "face";
    case CandidateVerdict::kDuplicate: return "duplicate";
    case CandidateVerdict::kAtBorder: return "at_border";
    case CandidateVerdict::kOverMaxFaces: return "over_max_faces";
    case CandidateVerdict::kUnverified: return "unverified";
  }
  return "?";
}

}  // namespace mexi
