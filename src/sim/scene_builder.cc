#include "sim/scene_builder.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <unistd.h>

#include <spdlog/spdlog.h>

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <iterator>
#include <optional>
#include <string_view>
#include <filesystem>
#include <fstream>
#include <functional>
#include <vector>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "common/input_error.h"
#include "common/whole_file.h"
#include "sim/media_io.h"

namespace mexi {

namespace fs = std::filesystem;

namespace {

// faces are textured at this height; LFW crops (25 px) are upscaled to it
constexpr int kTextureHeight_px = 128;

std::string Rgb(const Eigen::Vector3d& c) { return fmt::format("{:.3f} {:.3f} {:.3f} 1", c.x(), c.y(), c.z()); }

// a photograph is at most this large (the largest shipped one, data/faces, is under 1 MB)
constexpr std::size_t kMaxPictureBytes = 32u << 20;

// the LFW subset is greyscale: tint it with a skin tone, as a sepia print would be, so that
// the picture's skin is skin-coloured to the eyes (docs/scene.md); BGRA loses its alpha
cv::Mat ToBgr(cv::Mat img) {
  if (img.channels() == 1) {
    cv::Mat grey;
    img.convertTo(grey, CV_32F, 1.0 / 255.0);
    const cv::Mat channels[] = {grey * (140.0 * 1.2), grey * (172.0 * 1.2), grey * (224.0 * 1.2)};  // B, G, R
    cv::Mat tinted;
    cv::merge(channels, 3, tinted);
    tinted.convertTo(img, CV_8UC3);
  } else if (img.channels() == 4) {
    cv::cvtColor(img, img, cv::COLOR_BGRA2BGR);
  }
  return img;
}

// the picture a face texture is made of: a photograph's bytes, or a drawn face's pixels
struct FaceSource {
  std::string path;   // the photograph's file; empty for a drawn face
  std::string bytes;  // its content
  cv::Mat drawn;      // a drawn face (drawn:NAME)
};

// missing, and not a regular file or too large: two messages (a third, not decodable, is DecodePicture's)
FaceSource ReadFaceSource(const Scenario& s, const ActorSpec& a, const std::string& data_dir) {
  const auto colon = a.texture.find(':');
  const std::string scheme = a.texture.substr(0, colon), what = a.texture.substr(colon + 1);
  if (scheme == "drawn") return {"", "", DrawFace(what)};
  const std::string path = scheme == "photo" ? fmt::format("{}/faces/{}.png", data_dir, what)
                                             : fmt::format("{}/lfw/face_{:03d}.png", data_dir, std::stoi(what));
  const std::string what_texture = fmt::format("texture '{}' of actor '{}'", a.texture, a.name);
  std::error_code ec;
  if (!fs::exists(path, ec)) {
    throw InputError(s.file, a.line,
                     fmt::format("{} not found at {} (run tools/setup.sh to extract the photographs from Debian's "
                                 "python3-skimage)",
                                 what_texture, path));
  }
  try {
    return {path, ReadInputFile(path, kMaxPictureBytes), {}};
  } catch (const InputError& e) {
    throw InputError(s.file, a.line, fmt::format("{}: {}", what_texture, e.what()));
  }
}

cv::Mat DecodePicture(const Scenario& s, const ActorSpec& a, const FaceSource& source) {
  if (source.path.empty()) return source.drawn;
  cv::Mat img = DecodeImageQuietly(source.bytes, cv::IMREAD_UNCHANGED);
  if (img.empty()) {
    throw InputError(s.file, a.line,
                     fmt::format("texture '{}' of actor '{}': cannot decode {} (corrupt or not an image)", a.texture,
                                 a.name, source.path));
  }
  return ToBgr(img);
}

// A face texture as the scene uses it: the PNG file written to assets/, and the size of the
// picture it was made of (its aspect sets the board's height).
struct FaceTexture {
  std::string png;
  std::int32_t picture_cols = 0, picture_rows = 0;
};

// Decoded, tinted, resized and encoded once, then cached across runs in the data folder,
// keyed by content: the source's bytes (a drawn face's pixels) and what shapes the texture
// from them. An entry is the magic, the picture's size and the PNG; written whole (a
// temporary name, renamed). A data folder that cannot be written only goes without.
constexpr char kCacheMagic[8] = {'M', 'E', 'X', 'T', 'E', 'X', '0', '1'};
// bump when ToBgr, the resize or the encoding change
constexpr char kTextureRecipe[] = "tint-1.2 cubic libpng-1-rle";

std::uint64_t Fnv1a(std::string_view bytes, std::uint64_t h = 14695981039346656037ull) {
  for (const char c : bytes) h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ull;
  return h;
}

fs::path CachePath(const std::string& data_dir, const FaceSource& source) {
  const std::string_view content = source.path.empty()
                                       ? std::string_view(reinterpret_cast<const char*>(source.drawn.data),
                                                          source.drawn.total() * source.drawn.elemSize())
                                       : std::string_view(source.bytes);
  const std::string recipe = fmt::format("{} h{} {} {}x{}", kTextureRecipe, kTextureHeight_px,
                                         source.path.empty() ? "drawn" : "file", source.drawn.cols, source.drawn.rows);
  return fs::path(data_dir) / "cache" / "textures" /
         fmt::format("{:016x}-{:016x}-{}.tex", Fnv1a(recipe), Fnv1a(content), content.size());
}

std::optional<FaceTexture> ReadCachedTexture(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  const std::string bytes((std::istreambuf_iterator<char>(in)), {});
  constexpr std::size_t kHeader = sizeof kCacheMagic + 2 * sizeof(std::int32_t);
  constexpr char kPng[8] = {'\x89', 'P', 'N', 'G', '\r', '\n', '\x1a', '\n'};
  if (bytes.size() <= kHeader + sizeof kPng || bytes.compare(0, sizeof kCacheMagic, kCacheMagic, sizeof kCacheMagic) ||
      bytes.compare(kHeader, sizeof kPng, kPng, sizeof kPng)) {
    return std::nullopt;  // not an entry (cut short, another version): made again
  }
  FaceTexture t;
  std::memcpy(&t.picture_cols, bytes.data() + sizeof kCacheMagic, sizeof(std::int32_t));
  std::memcpy(&t.picture_rows, bytes.data() + sizeof kCacheMagic + sizeof(std::int32_t), sizeof(std::int32_t));
  if (t.picture_cols <= 0 || t.picture_rows <= 0) return std::nullopt;
  t.png = bytes.substr(kHeader);
  return t;
}

void WriteCachedTexture(const fs::path& path, const FaceTexture& t) {
  std::error_code ec;
  fs::create_directories(path.parent_path(), ec);
  // the pid in the temporary name: runs of a batch may make the same entry at once
  PendingFile file(path, path.string() + fmt::format(".{}.part", ::getpid()));
  {
    std::ofstream out(file.part(), std::ios::binary | std::ios::trunc);
    out.write(kCacheMagic, sizeof kCacheMagic);
    out.write(reinterpret_cast<const char*>(&t.picture_cols), sizeof t.picture_cols);
    out.write(reinterpret_cast<const char*>(&t.picture_rows), sizeof t.picture_rows);
    out.write(t.png.data(), static_cast<std::streamsize>(t.png.size()));
    out.flush();
    if (!out) {
      spdlog::debug("texture cache: cannot write {}", file.part().string());
      return;  // the pending file is removed
    }
  }
  try {
    file.Commit();
  } catch (const WriteError& e) {
    spdlog::debug("texture cache: {}", e.what());
  }
}

// the texture from the picture: resized to the texture height, written as PNG to `asset`
FaceTexture MakeFaceTexture(const cv::Mat& picture, const fs::path& asset) {
  const double aspect = static_cast<double>(picture.rows) / picture.cols;
  cv::Mat texture;
  cv::resize(picture, texture, cv::Size(static_cast<int>(std::lround(kTextureHeight_px / aspect)), kTextureHeight_px),
             0, 0, cv::INTER_CUBIC);
  if (!media::WritePng(asset.string(), texture)) {
    throw InputError(asset.string(), 0, "cannot write the face texture (is the output folder writable?)");
  }
  std::ifstream in(asset, std::ios::binary);
  return {std::string((std::istreambuf_iterator<char>(in)), {}), picture.cols, picture.rows};
}

// the face texture of actor `a` in `asset`: from the cache, else made (and cached)
FaceTexture WriteFaceTexture(const Scenario& s, const ActorSpec& a, const std::string& data_dir,
                             const fs::path& asset) {
  const FaceSource source = ReadFaceSource(s, a, data_dir);
  const fs::path cached = CachePath(data_dir, source);
  if (std::optional<FaceTexture> hit = ReadCachedTexture(cached)) {
    std::ofstream out(asset, std::ios::binary | std::ios::trunc);
    out.write(hit->png.data(), static_cast<std::streamsize>(hit->png.size()));
    out.flush();
    if (!out) throw InputError(asset.string(), 0, "cannot write the face texture (is the output folder writable?)");
    return *hit;
  }
  FaceTexture made = MakeFaceTexture(DecodePicture(s, a, source), asset);
  WriteCachedTexture(cached, made);
  return made;
}

void AppendFace(std::string* xml_asset, std::string* xml_body, const BuiltActor& b, const std::string& texture_file) {
  *xml_asset += fmt::format(
      "    <texture name=\"tex_{0}\" type=\"2d\" file=\"{1}\"/>\n"
      "    <material name=\"mat_{0}\" texture=\"tex_{0}\" specular=\"0\" emission=\"0.25\"/>\n",
      b.name, texture_file);
  // the board's front is the body's +x; xyaxes keep the picture upright and unmirrored
  *xml_body += fmt::format(
      "    <body name=\"{0}\" mocap=\"true\">\n"
      "      <geom type=\"box\" size=\"{1:.4f} {2:.4f} 0.004\" xyaxes=\"0 1 0 0 0 1\" material=\"mat_{3}\"/>\n"
      "      <geom type=\"ellipsoid\" size=\"0.06 {4:.4f} {5:.4f}\" pos=\"-0.065 0 0.01\" rgba=\"0.18 0.12 0.08 1\"/>\n"
      "      <geom type=\"cylinder\" size=\"0.035 0.05\" pos=\"-0.04 0 {6:.4f}\" rgba=\"0.2 0.25 0.45 1\"/>\n"
      "      <geom type=\"box\" size=\"0.1 0.19 0.3\" pos=\"-0.05 0 {7:.4f}\" rgba=\"0.18 0.28 0.55 1\"/>\n"
      "    </body>\n",
      b.body, 0.5 * b.width_m, 0.5 * b.height_m, b.name, 0.48 * b.width_m, 0.5 * b.height_m, -0.5 * b.height_m - 0.04,
      -0.5 * b.height_m - 0.38);
}

void AppendTux(std::string* xml, const BuiltActor& b) {
  // Tux, the Linux penguin, of primitives: black body and head, white belly, yellow beak and feet
  *xml += fmt::format(
      "    <body name=\"{}\" mocap=\"true\">\n"
      "      <geom type=\"ellipsoid\" size=\"0.09 0.085 0.14\" rgba=\"0.06 0.06 0.07 1\"/>\n"
      "      <geom type=\"ellipsoid\" size=\"0.05 0.065 0.11\" pos=\"0.045 0 -0.01\" rgba=\"0.96 0.96 0.94 1\"/>\n"
      "      <geom type=\"sphere\" size=\"0.065\" pos=\"0 0 0.17\" rgba=\"0.06 0.06 0.07 1\"/>\n"
      "      <geom type=\"sphere\" size=\"0.016\" pos=\"0.05 0.022 0.19\" rgba=\"0.96 0.96 0.94 1\"/>\n"
      "      <geom type=\"sphere\" size=\"0.016\" pos=\"0.05 -0.022 0.19\" rgba=\"0.96 0.96 0.94 1\"/>\n"
      "      <geom type=\"ellipsoid\" size=\"0.035 0.03 0.014\" pos=\"0.07 0 0.155\" rgba=\"0.98 0.75 0.05 1\"/>\n"
      "      <geom type=\"ellipsoid\" size=\"0.045 0.03 0.012\" pos=\"0.04 0.045 -0.145\" rgba=\"0.98 0.75 0.05 1\"/>\n"
      "      <geom type=\"ellipsoid\" size=\"0.045 0.03 0.012\" pos=\"0.04 -0.045 -0.145\" rgba=\"0.98 0.75 0.05 "
      "1\"/>\n"
      "      <geom type=\"ellipsoid\" size=\"0.02 0.015 0.08\" pos=\"0 0.09 0\" euler=\"-0.3 0 0\" rgba=\"0.06 0.06 "
      "0.07 1\"/>\n"
      "      <geom type=\"ellipsoid\" size=\"0.02 0.015 0.08\" pos=\"0 -0.09 0\" euler=\"0.3 0 0\" rgba=\"0.06 0.06 "
      "0.07 1\"/>\n"
      "    </body>\n",
      b.body);
}

}  // namespace

cv::Mat DecodeImageQuietly(const std::string& bytes, int flags) {
  if (bytes.empty()) return {};
  const std::vector<unsigned char> buffer(bytes.begin(), bytes.end());
  // libpng (through OpenCV) prints "libpng error: ..." on stderr before it gives up on a corrupt
  // file: the caller's one-line error says it instead. stderr is away for the decode only.
  std::fflush(stderr);
  const int saved = ::dup(STDERR_FILENO);
  const int null = ::open("/dev/null", O_WRONLY | O_CLOEXEC);
  if (saved >= 0 && null >= 0) ::dup2(null, STDERR_FILENO);
  cv::Mat img = media::DecodeImage(buffer, flags);
  if (saved >= 0 && null >= 0) ::dup2(saved, STDERR_FILENO);
  if (null >= 0) ::close(null);
  if (saved >= 0) ::close(saved);
  return img;
}

cv::Mat DrawFace(const std::string& name) {
  // a friendly drawn face whose tones follow the name, so scenarios can ask for several
  const std::size_t h = std::hash<std::string>{}(name);
  const cv::Scalar skins[] = {{150, 185, 230}, {120, 160, 215}, {95, 135, 190}, {80, 115, 170}, {165, 195, 235}};
  const cv::Scalar hairs[] = {{20, 30, 45}, {30, 60, 110}, {15, 15, 15}, {60, 90, 140}};
  const cv::Scalar skin = skins[h % 5], hair = hairs[(h / 5) % 4];
  const int w = 112, ht = 128;
  cv::Mat img(ht, w, CV_8UC3, cv::Scalar(200, 200, 200));
  cv::ellipse(img, {56, 36}, {56, 38}, 0, 180, 360, hair, cv::FILLED, cv::LINE_AA);
  cv::ellipse(img, {56, 66}, {50, 62}, 0, 0, 360, skin, cv::FILLED, cv::LINE_AA);
  cv::ellipse(img, {56, 20}, {48, 18}, 0, 180, 360, hair, cv::FILLED, cv::LINE_AA);
  const cv::Scalar dark(40, 35, 35), lip(70, 70, 160);
  cv::line(img, {22, 42}, {46, 40}, dark, 4, cv::LINE_AA);
  cv::line(img, {66, 40}, {90, 42}, dark, 4, cv::LINE_AA);
  cv::ellipse(img, {35, 52}, {10, 6}, 0, 0, 360, cv::Scalar(235, 235, 235), cv::FILLED, cv::LINE_AA);
  cv::ellipse(img, {77, 52}, {10, 6}, 0, 0, 360, cv::Scalar(235, 235, 235), cv::FILLED, cv::LINE_AA);
  cv::circle(img, {35, 52}, 5, dark, cv::FILLED, cv::LINE_AA);
  cv::circle(img, {77, 52}, 5, dark, cv::FILLED, cv::LINE_AA);
  cv::line(img, {56, 58}, {52, 78}, skin * 0.75, 3, cv::LINE_AA);
  cv::ellipse(img, {56, 97}, {20, 7}, 0, 0, 360, lip, cv::FILLED, cv::LINE_AA);
  cv::line(img, {38, 97}, {74, 97}, dark, 2, cv::LINE_AA);
  return img;
}

namespace {

// a face board: the picture as its texture (written to assets/), at a real face's width
void AppendFaceActor(const Scenario& s, const ActorSpec& a, const SceneBuildOptions& o, BuiltActor* b,
                     std::string* xml_asset, std::string* xml_body) {
  const std::string file = fmt::format("assets/{}.png", a.name);
  const FaceTexture texture = WriteFaceTexture(s, a, o.data_dir, fs::path(o.out_dir) / file);
  const double aspect = static_cast<double>(texture.picture_rows) / texture.picture_cols;
  b->width_m = a.size_m > 0 ? a.size_m : kFaceWidth_m;
  b->height_m = b->width_m * aspect;
  b->radius_m = 0.5 * std::hypot(b->width_m, b->height_m);
  AppendFace(xml_asset, xml_body, *b, file);
}

// the toy: two balls of its two colours, side by side
void AppendToy(const ActorSpec& a, BuiltActor* b, std::string* xml_body) {
  const double r = a.size_m > 0 ? 0.25 * a.size_m : 0.035;
  b->width_m = 4 * r;
  b->height_m = 2 * r;
  b->radius_m = 2 * r;
  *xml_body += fmt::format(
      "    <body name=\"{}\" mocap=\"true\">\n"
      "      <geom type=\"sphere\" size=\"{:.4f}\" pos=\"0 {:.4f} 0\" rgba=\"{}\"/>\n"
      "      <geom type=\"sphere\" size=\"{:.4f}\" pos=\"0 {:.4f} 0\" rgba=\"{}\"/>\n"
      "    </body>\n",
      b->body, r, r, Rgb(a.color.value_or(Eigen::Vector3d(0.1, 0.75, 0.2))), r, -r,
      Rgb(a.color2.value_or(Eigen::Vector3d(0.8, 0.1, 0.8))));
}

void AppendBall(const ActorSpec& a, BuiltActor* b, std::string* xml_body) {
  const double r = a.size_m > 0 ? 0.5 * a.size_m : 0.04;
  b->width_m = b->height_m = 2 * r;
  b->radius_m = r;
  *xml_body += fmt::format(
      "    <body name=\"{}\" mocap=\"true\">\n"
      "      <geom type=\"sphere\" size=\"{:.4f}\" rgba=\"{}\"/>\n"
      "    </body>\n",
      b->body, r, Rgb(a.color.value_or(Eigen::Vector3d(1.0, 0.5, 0.1))));
}

}  // namespace

BuiltScene BuildScene(const Scenario& s, const SceneBuildOptions& o) {
  // the head model is included by MuJoCo, which reads whatever it is given: a regular file
  // of at most kMaxInputFileBytes, checked first (a FIFO or a device is refused, not read)
  CheckInputFile(o.head_model_path);
  const fs::path out(o.out_dir), assets = out / "assets";
  fs::create_directories(assets);
  BuiltScene built;
  std::string xml_asset, xml_body;
  for (const auto& a : s.actors) {
    BuiltActor b{a.name, a.type, "actor_" + a.name};
    switch (a.type) {
      case ActorType::kFace: {
        const auto t0 = std::chrono::steady_clock::now();
        AppendFaceActor(s, a, o, &b, &xml_asset, &xml_body);
        built.textures_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        break;
      }
      case ActorType::kTux:
        b.width_m = 0.2;
        b.height_m = 0.38;
        b.radius_m = 0.2;
        AppendTux(&xml_body, b);
        break;
      case ActorType::kToy: AppendToy(a, &b, &xml_body); break;
      case ActorType::kBall: AppendBall(a, &b, &xml_body); break;
    }
    built.actors.push_back(b);
  }
  const std::string xml = fmt::format(
      "<!-- generated from {} by mexi: the head model unchanged plus the scenario's actors -->\n"
      "<mujoco model=\"mexi_scene_{}\">\n"
      // MuJoCo resolves includes relative to this file's folder, even absolute ones
      "  <include file=\"{}\"/>\n"
      "  <asset>\n{}  </asset>\n"
      "  <worldbody>\n{}  </worldbody>\n"
      "</mujoco>\n",
      s.file, s.name, fs::relative(fs::absolute(o.head_model_path), fs::absolute(out)).string(), xml_asset, xml_body);
  built.xml_path = (out / "scene.xml").string();
  std::ofstream f(built.xml_path);
  f << xml;
  if (!f) throw InputError(built.xml_path, 0, "cannot write the scene file (is the output folder writable?)");
  return built;
}

}  // namespace mexi
