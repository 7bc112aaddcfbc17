#include "outputs/output_folder.h"

#include <fmt/format.h>
#include <unistd.h>

#include "common/input_error.h"
#include "common/whole_file.h"

namespace mexi {

namespace fs = std::filesystem;

const std::vector<std::string>& RunOutputNames() {
  static const std::vector<std::string> names = {"trace.csv",
                                                 "summary.json",
                                                 "state.png",
                                                 "video.mp4",
                                                 "speech.wav",
                                                 "report.html",
                                                 "scene.xml",
                                                 "assets",
                                                 "said",
                                                 "mux.log",
                                                 "trace.csv.part",
                                                 "summary.json.part",
                                                 "state.part.png",
                                                 "video.partial.mp4",
                                                 "video.sound.mp4",
                                                 "speech.wav.part",
                                                 "report.html.part",
                                                 "scene.xml.part"};
  return names;
}

namespace {

fs::path WithoutTrailingSlash(fs::path p) {
  p = p.lexically_normal();
  if (!p.has_filename() && p.has_parent_path()) p = p.parent_path();  // "out/x/" -> "out/x"
  return p;
}

// the topmost folder of `p`'s that does not exist yet (empty: all exist)
fs::path TopmostMissing(const fs::path& p) {
  fs::path made;
  std::error_code ec;
  for (fs::path q = p; !q.empty() && !fs::exists(q, ec); q = q.parent_path()) {
    made = q;
    if (q == q.parent_path()) break;
  }
  return made;
}

[[noreturn]] void CannotWrite(const fs::path& path, const std::error_code& ec) {
  throw WriteError(ec.value(), "cannot write " + path.string() + ": " + ec.message());
}

}  // namespace

OutputFolder::OutputFolder(const std::string& dir) : dir_(WithoutTrailingSlash(dir)) {
  std::error_code ec;
  if (fs::exists(dir_, ec) && !fs::is_directory(dir_, ec)) {
    throw InputError(dir_.string(), 0, "the output folder is a file");
  }
  if (fs::exists(dir_, ec) && access(dir_.c_str(), W_OK) != 0) {
    throw InputError(dir_.string(), 0, "the output folder is not writable");
  }
  const fs::path absolute = WithoutTrailingSlash(fs::absolute(dir_));
  const fs::path parent = absolute.parent_path();
  made_ = TopmostMissing(parent);
  fs::create_directories(parent, ec);
  staging_ = parent / fmt::format(".{}.starting-{}", absolute.filename().string(), ::getpid());
  fs::remove_all(staging_, ec);
  if (!fs::create_directory(staging_, ec)) {
    Abandon();
    throw InputError(dir_.string(), 0, "cannot create the output folder: " + ec.message());
  }
}

OutputFolder::~OutputFolder() { Abandon(); }

void OutputFolder::Abandon() {
  if (opened_) return;
  std::error_code ec;
  fs::remove_all(staging_, ec);
  if (!made_.empty()) fs::remove_all(made_, ec);
  opened_ = true;  // once
}

void OutputFolder::Open() {
  std::error_code ec;
  fs::create_directories(dir_, ec);
  if (ec) CannotWrite(dir_, ec);
  for (const auto& entry : fs::recursive_directory_iterator(staging_)) {
    if (entry.is_regular_file()) SyncFile(entry.path());
  }
  for (const std::string& name : RunOutputNames()) fs::remove_all(dir_ / name, ec);
  for (const char* name : {"assets", "scene.xml"}) {
    if (!fs::exists(staging_ / name)) continue;
    fs::rename(staging_ / name, dir_ / name, ec);
    if (ec) CannotWrite(dir_ / name, ec);
  }
  fs::remove_all(staging_, ec);
  opened_ = true;
}

}  // namespace mexi
