#include "evaluation/perceive_media.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/videoio.hpp>

#include "common/input_error.h"
#include "common/whole_file.h"
#include "outputs/image_file.h"
#include "outputs/output_folder.h"
#include "outputs/video_recorder.h"
#include "perception/faces/face_verifier.h"
#include "perception/perception.h"
#include "rig/run_config.h"
#include "sim/media_io.h"
#include "sim/scene_builder.h"

namespace mexi {

namespace {
namespace fs = std::filesystem;

bool IsImageFile(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  for (auto& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext == ".png" || ext == ".jpg" || ext == ".jpeg" || ext == ".bmp" || ext == ".ppm" || ext == ".tif" ||
         ext == ".tiff" || ext == ".webp";
}

// why each skin region is or is not a face (--debug): the box of the region, the best window
nlohmann::json CandidatesJson(const EyeResult& r) {
  nlohmann::json candidates = nlohmann::json::array();
  for (const FaceCandidate& c : r.face_candidates) {
    nlohmann::json cj = {{"verdict", std::string(Name(c.verdict))},
                         {"region_box", {c.region_box.x, c.region_box.y, c.region_box.width, c.region_box.height}}};
    if (c.match.valid) {
      cj["window"] = {std::lround(c.match.x_px), std::lround(c.match.y_px), std::lround(c.match.width_px()),
                      std::lround(c.match.height_px())};
      cj["score"] = c.match.score;
    }
    if (c.verifier_score) cj["verifier_score"] = *c.verifier_score;
    candidates.push_back(cj);
  }
  return candidates;
}

nlohmann::json FrameJson(int index, double t_s, const EyeResult& r, bool debug) {
  nlohmann::json percepts = nlohmann::json::array();
  for (const auto& p : r.percepts) {
    nlohmann::json pj = {{"type", std::string(Name(p.type))},
                         {"strength", p.strength},
                         {"box", {p.box_x, p.box_y, p.box_w, p.box_h}},
                         {"azimuth_rad", p.azimuth_rad},
                         {"elevation_rad", p.elevation_rad}};
    pj["distance_m"] = std::isnan(p.distance_m) ? nlohmann::json(nullptr) : nlohmann::json(p.distance_m);
    percepts.push_back(pj);
  }
  nlohmann::json frame = {{"frame", index}, {"t", t_s}, {"percepts", percepts}};
  if (debug) frame["face_candidates"] = CandidatesJson(r);
  return frame;
}

// an image or a video file is read only if it is a regular file of at most this size
constexpr std::size_t kMaxVideoBytes = std::size_t{16} << 30;

// each kind of input with its own backend: V4L2 for a camera, OpenCV's image sequence for a
// pattern (frame_%04d.png), FFmpeg for a file. CAP_ANY would probe GStreamer and libgphoto2
// first, which print their own lines (and libgphoto2 leaks) for a file that is not a video.
media::VideoReader OpenVideo(const std::string& input) {
  media::VideoReader capture;
  const bool is_index = !input.empty() && input.size() <= 3 && std::all_of(input.begin(), input.end(), ::isdigit);
  if (is_index) {
    capture.open(std::stoi(input), cv::CAP_V4L2);
  } else if (input.rfind("/dev/", 0) == 0) {
    capture.open(input, cv::CAP_V4L2);
  } else if (input.find('%') != std::string::npos) {
    capture.open(input, cv::CAP_IMAGES);
  } else {
    CheckMediaFile(input, kMaxVideoBytes, "cannot open the video");
    capture.open(input, cv::CAP_FFMPEG);
    if (!capture.isOpened()) {
      throw InputError(input, 0, "cannot open the video: not an image or a video FFmpeg can decode");
    }
  }
  if (!capture.isOpened()) throw InputError(input, 0, "cannot open the video or camera");
  return capture;
}

void PerceiveImage(const PerceiveSpec& a, const PerceptionConfig& config, const fs::path& out, nlohmann::json* frames) {
  cv::Mat image = ReadImageFile(a.input);
  Perception perception(config, CameraIntrinsics{image.cols, image.rows, a.fovy_deg});
  EyeResult result;
  perception.ProcessEye(image, Eye::kLeft, &result);
  frames->push_back(FrameJson(0, 0.0, result, a.debug));
  DrawOverlay(image, result, a.debug ? OverlayDetail::kDebug : OverlayDetail::kPercepts);
  const std::string annotated = (out / (fs::path(a.input).stem().string() + "_annotated.png")).string();
  WriteImageFile(annotated, image);
}

// a video file, or a camera: a number or a device path
void PerceiveVideo(const PerceiveSpec& a, const PerceptionConfig& config, const fs::path& out, nlohmann::json* frames) {
  media::VideoReader capture = OpenVideo(a.input);
  double fps = capture.get(cv::CAP_PROP_FPS);
  if (!(fps > 0 && fps < 1000)) fps = 25.0;
  cv::Mat frame;
  if (!capture.read(frame) || frame.empty()) throw InputError(a.input, 0, "the video has no frames it can decode");
  Perception perception(config, CameraIntrinsics{frame.cols, frame.rows, a.fovy_deg});
  cv::Size size(frame.cols + (frame.cols & 1), frame.rows + (frame.rows & 1));
  VideoRecorder video((out / "annotated.mp4").string(), size, fps);
  EyeResult result;
  cv::Mat even;
  for (int i = 0; !frame.empty() && (a.max_frames == 0 || i < a.max_frames); ++i) {
    perception.ProcessEye(frame, Eye::kLeft, &result);
    frames->push_back(FrameJson(i, i / fps, result, a.debug));
    DrawOverlay(frame, result, a.debug ? OverlayDetail::kDebug : OverlayDetail::kPercepts);
    cv::copyMakeBorder(frame, even, 0, size.height - frame.rows, 0, size.width - frame.cols, cv::BORDER_REPLICATE);
    video.Write(even);
    if (!capture.read(frame)) break;
  }
  video.Close();
}

}  // namespace

PerceptionConfig RealImageConfig(const std::string& config_path, const std::string& detector, bool verify) {
  // real images: the config's camera detector, unless named here
  PerceptionConfig config =
      ForCameraImages(LoadPerceptionConfig(config_path.empty() ? DefaultRunConfig().perception_config : config_path));
  if (!detector.empty()) {
    config.face.detector = *FaceDetectorKindNamed(detector);
  } else if (verify) {
    config.face.detector = FaceDetectorKind::kRatioTemplate;  // the verifier checks the template's windows
  }
  if (verify && config.face.verifier.model.empty()) {
    config.face.verifier.model = ProjectRoot() + "/" + kFaceVerifierModelRelPath;
  }
  return config;
}

std::size_t PerceiveMedia(const PerceiveSpec& spec, const PerceptionConfig& config) {
  // staged and swapped in whole when every frame is done (outputs/output_folder.h); a failure
  // leaves the folder as it was. An earlier input's annotated image is replaced too
  OutputFolder folder(
      spec.out_dir,
      OwnedNames{{"percepts.json", "annotated.mp4"}, {"_annotated.png", ".part", ".part.png", ".partial.mp4"}},
      Unfinished::kDiscard);
  nlohmann::json frames = nlohmann::json::array();
  const fs::path out = folder.staging();
  try {
    if (IsImageFile(spec.input))
      PerceiveImage(spec, config, out, &frames);
    else
      PerceiveVideo(spec, config, out, &frames);
    WriteWholeFile(out / "percepts.json", frames.dump(1) + "\n");
  } catch (const WriteError& e) {
    throw WriteError(e.code().value(), folder.InFinalTerms(e.what()));  // the file it would have been
  }
  folder.Commit();
  return frames.size();
}

}  // namespace mexi
