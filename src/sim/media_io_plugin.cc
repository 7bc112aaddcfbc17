// libmexi_media_io.so: OpenCV's imgcodecs and videoio behind sim/media_io.h, loaded with dlopen
// the first time a process reads or writes an image file or a video (sim/media_io.cc).

#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include "sim/media_io.h"

namespace mexi::media {
namespace {

class Reader final : public ReaderImpl {
 public:
  bool Open(const std::string& path, int api) override { return capture_.open(path, api); }
  bool Open(int index, int api) override { return capture_.open(index, api); }
  bool IsOpened() const override { return capture_.isOpened(); }
  bool Read(cv::Mat* frame) override { return capture_.read(*frame); }
  double Get(int property) const override { return capture_.get(property); }
  void Release() override { capture_.release(); }

 private:
  cv::VideoCapture capture_;
};

class Writer final : public WriterImpl {
 public:
  bool Open(const std::string& path, int api, int fourcc, double fps, cv::Size size, bool color) override {
    return writer_.open(path, api, fourcc, fps, size, color);
  }
  bool IsOpened() const override { return writer_.isOpened(); }
  void Write(const cv::Mat& frame) override { writer_.write(frame); }
  void Release() override { writer_.release(); }

 private:
  cv::VideoWriter writer_;
};

cv::Mat Decode(const std::vector<unsigned char>& bytes, int flags) { return cv::imdecode(bytes, flags); }
bool Write(const std::string& path, const cv::Mat& image, const std::vector<int>& params) {
  return cv::imwrite(path, image, params);
}
std::unique_ptr<ReaderImpl> NewReader() { return std::make_unique<Reader>(); }
std::unique_ptr<WriterImpl> NewWriter() { return std::make_unique<Writer>(); }

}  // namespace
}  // namespace mexi::media

extern "C" __attribute__((visibility("default"))) const mexi::media::MediaIoApi* mexi_media_io_api() {
  using namespace mexi::media;
  static const MediaIoApi api{kMediaIoApiVersion, &Decode, &Write, &NewReader, &NewWriter};
  return &api;
}
