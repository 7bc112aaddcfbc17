#include "sim/media_io.h"

#include <dlfcn.h>

#include <atomic>
#include <filesystem>
#include <mutex>
#include <stdexcept>

namespace mexi::media {

namespace {

namespace fs = std::filesystem;

constexpr char kPluginFile[] = "libmexi_media_io.so";
std::atomic<bool> g_loaded{false};

// beside the running executable first (mexi in the build folder), then where the build put it
// (the test executables live in folders of their own)
std::vector<std::string> PluginCandidates() {
  std::vector<std::string> paths;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) paths.push_back((exe.parent_path() / kPluginFile).string());
#ifdef MEXI_MEDIA_IO_PLUGIN
  paths.emplace_back(MEXI_MEDIA_IO_PLUGIN);
#endif
  return paths;
}

const MediaIoApi& LoadApi() {
  static const MediaIoApi* api = [] {
    std::string errors;
    for (const std::string& path : PluginCandidates()) {
      // local: the OpenCV I/O symbols stay the plugin's; lazy: of its ~240 libraries' functions
      // only those called are bound (RTLD_NOW took 0.3 s)
      void* handle = dlopen(path.c_str(), RTLD_LAZY | RTLD_LOCAL);
      if (handle == nullptr) {
        const char* e = dlerror();
        errors += "; " + (e ? std::string(e) : path);
        continue;
      }
      const auto entry = reinterpret_cast<const MediaIoApi* (*)()>(dlsym(handle, "mexi_media_io_api"));
      const MediaIoApi* found = entry ? entry() : nullptr;
      if (found != nullptr && found->version == kMediaIoApiVersion) {
        g_loaded = true;
        return found;
      }
      errors += "; " + path + ": not the plugin of this build";
    }
    throw std::runtime_error(std::string("cannot load OpenCV's image and video I/O (") + kPluginFile + ")" + errors);
  }();
  return *api;
}

}  // namespace

cv::Mat DecodeImage(const std::vector<unsigned char>& bytes, int flags) { return LoadApi().decode_image(bytes, flags); }

bool WriteImage(const std::string& path, const cv::Mat& image, const std::vector<int>& params) {
  return LoadApi().write_image(path, image, params);
}

bool Loaded() { return g_loaded; }

bool VideoReader::open(const std::string& path, int api) {
  if (!impl_) impl_ = LoadApi().new_reader();
  return impl_->Open(path, api);
}

bool VideoReader::open(int index, int api) {
  if (!impl_) impl_ = LoadApi().new_reader();
  return impl_->Open(index, api);
}

bool VideoWriter::open(const std::string& path, int api, int fourcc, double fps, cv::Size size, bool color) {
  if (!impl_) impl_ = LoadApi().new_writer();
  return impl_->Open(path, api, fourcc, fps, size, color);
}

}  // namespace mexi::media
