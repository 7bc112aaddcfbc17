#pragma once
// Image files and videos through OpenCV's imgcodecs and videoio, loaded the first time one is
// used: they live in a plugin, libmexi_media_io.so (media_io_plugin.cc), that mexi loads with
// dlopen. Linked into mexi, Debian's two modules bring ~240 shared libraries (GDAL, GStreamer,
// FFmpeg, ...) that every process mapped and relocated before main, 0.2 s of a run's start-up
// (docs/performance.md, "Start-up"). A run whose face textures are cached and that records no
// video does not load the plugin: its PNG files are written by WritePng.
//
// The same calls as OpenCV's (cv::imdecode, cv::imwrite, cv::VideoCapture, cv::VideoWriter),
// the same results: the plugin forwards to them. The constants (cv::IMREAD_*, cv::CAP_*) are
// OpenCV's, from its headers (they need no library).

#include <memory>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace mexi::media {

/// cv::imdecode. @throws std::runtime_error when the plugin cannot be loaded.
cv::Mat DecodeImage(const std::vector<unsigned char>& bytes, int flags);
/// cv::imwrite (format from the extension); may throw cv::Exception as it does.
bool WriteImage(const std::string& path, const cv::Mat& image, const std::vector<int>& params = {});

/// Whether WritePng takes `image`: 8 bits a channel, grey, BGR or BGRA.
bool PngWritable(const cv::Mat& image);
/// Writes `image` (PngWritable) as a PNG file with libpng in this process, without the plugin:
/// a run's plot and the percept images cost no 240 libraries (the same pixels as imwrite's PNG,
/// with its compression settings). false when it cannot be written (errno says why, where the
/// system did).
bool WritePng(const std::string& path, const cv::Mat& image);

/// Whether this process has loaded the plugin (for the start-up's figures and tests).
bool Loaded();

/// cv::VideoWriter::fourcc, without the library.
constexpr int Fourcc(char c1, char c2, char c3, char c4) {
  return (c1 & 255) + ((c2 & 255) << 8) + ((c3 & 255) << 16) + ((c4 & 255) << 24);
}

/// What the plugin implements; the classes below hold one.
class ReaderImpl {
 public:
  virtual ~ReaderImpl() = default;
  virtual bool Open(const std::string& path, int api) = 0;
  virtual bool Open(int index, int api) = 0;
  virtual bool IsOpened() const = 0;
  virtual bool Read(cv::Mat* frame) = 0;
  virtual double Get(int property) const = 0;
  virtual void Release() = 0;
};
class WriterImpl {
 public:
  virtual ~WriterImpl() = default;
  virtual bool Open(const std::string& path, int api, int fourcc, double fps, cv::Size size, bool color) = 0;
  virtual bool IsOpened() const = 0;
  virtual void Write(const cv::Mat& frame) = 0;
  virtual void Release() = 0;
};

/// cv::VideoCapture: a camera or a video file. The plugin is loaded at the first open.
class VideoReader {
 public:
  VideoReader() = default;
  VideoReader(const std::string& path, int api) { open(path, api); }
  bool open(const std::string& path, int api);
  bool open(int index, int api);
  bool isOpened() const { return impl_ && impl_->IsOpened(); }
  bool read(cv::Mat& frame) { return impl_ && impl_->Read(&frame); }
  double get(int property) const { return impl_ ? impl_->Get(property) : 0.0; }
  void release() {
    if (impl_) impl_->Release();
  }

 private:
  std::unique_ptr<ReaderImpl> impl_;
};

/// cv::VideoWriter. The plugin is loaded at the first open.
class VideoWriter {
 public:
  bool open(const std::string& path, int api, int fourcc, double fps, cv::Size size, bool color = true);
  bool isOpened() const { return impl_ && impl_->IsOpened(); }
  void write(const cv::Mat& frame) {
    if (impl_) impl_->Write(frame);
  }
  void release() {
    if (impl_) impl_->Release();
  }

 private:
  std::unique_ptr<WriterImpl> impl_;
};

/// The plugin's one entry point (extern "C" mexi_media_io_api): its functions.
struct MediaIoApi {
  int version = 0;
  cv::Mat (*decode_image)(const std::vector<unsigned char>& bytes, int flags) = nullptr;
  bool (*write_image)(const std::string& path, const cv::Mat& image, const std::vector<int>& params) = nullptr;
  std::unique_ptr<ReaderImpl> (*new_reader)() = nullptr;
  std::unique_ptr<WriterImpl> (*new_writer)() = nullptr;
};
inline constexpr int kMediaIoApiVersion = 1;

}  // namespace mexi::media
