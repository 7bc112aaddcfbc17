#pragma once
// What tests of output folders read: the staging folder a running writer fills beside its
// folder (src/outputs/output_folder.h), a folder's files with their bytes, and whether a file is
// whole as a file of its kind.

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

namespace mexi::testing {

inline std::string ReadBytes(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

/// The staging folders beside `out` (`.<name>.staging-<pid>`), oldest name first.
inline std::vector<std::filesystem::path> StagingFolders(const std::filesystem::path& out) {
  std::vector<std::filesystem::path> found;
  const std::string prefix = "." + out.filename().string() + ".staging-";
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(out.parent_path(), ec)) {
    if (e.path().filename().string().rfind(prefix, 0) == 0) found.push_back(e.path());
  }
  std::sort(found.begin(), found.end());
  return found;
}

/// `name` in the staging folder of the writer running into `out` (where its trace grows), or
/// an empty path while there is none.
inline std::filesystem::path StagedFile(const std::filesystem::path& out, const std::string& name) {
  const auto staging = StagingFolders(out);
  return staging.empty() ? std::filesystem::path() : staging.back() / name;
}

/// Every entry under `dir` with a file's bytes ("<folder>" for a folder); empty when `dir` is absent.
inline std::map<std::string, std::string> Snapshot(const std::filesystem::path& dir) {
  std::map<std::string, std::string> entries;
  if (!std::filesystem::exists(dir)) return entries;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir)) {
    entries[std::filesystem::relative(e.path(), dir).string()] = e.is_regular_file() ? ReadBytes(e.path()) : "<folder>";
  }
  return entries;
}

namespace whole {

inline std::uint32_t Le32(const std::string& b, std::size_t at) {
  std::uint32_t v = 0;
  for (int i = 3; i >= 0; --i) v = (v << 8) | static_cast<unsigned char>(b[at + i]);
  return v;
}

inline std::uint64_t Be(const std::string& b, std::size_t at, int bytes) {
  std::uint64_t v = 0;
  for (int i = 0; i < bytes; ++i) v = (v << 8) | static_cast<unsigned char>(b[at + i]);
  return v;
}

// one row per line, as many fields as the header, the last line ended
inline std::string Csv(const std::string& b) {
  if (b.empty() || b.back() != '\n') return "no newline at the end";
  std::istringstream in(b);
  std::string line;
  std::getline(in, line);
  if (line.find(',') == std::string::npos) return "no header";
  const auto fields = std::count(line.begin(), line.end(), ',');
  while (std::getline(in, line)) {
    if (std::count(line.begin(), line.end(), ',') != fields) return "a row of another width";
  }
  return "";
}

// the signature, then chunks that end with IEND at the end of the file
inline std::string Png(const std::string& b) {
  if (b.size() < 8 || b.compare(0, 8, "\x89PNG\r\n\x1a\n") != 0) return "no PNG signature";
  for (std::size_t at = 8; at + 12 <= b.size();) {
    const std::size_t length = Be(b, at, 4);
    if (b.compare(at + 4, 4, "IEND") == 0) return at + 12 == b.size() ? "" : "bytes after IEND";
    at += 12 + length;
  }
  return "no IEND chunk";
}

// RIFF/WAVE whose sizes match the file's
inline std::string Wav(const std::string& b) {
  if (b.size() < 12 || b.compare(0, 4, "RIFF") != 0 || b.compare(8, 4, "WAVE") != 0) return "no RIFF/WAVE header";
  if (Le32(b, 4) + 8 != b.size()) return "the RIFF size is not the file's";
  for (std::size_t at = 12; at + 8 <= b.size(); at += 8 + Le32(b, at + 4) + (Le32(b, at + 4) & 1)) {
    if (b.compare(at, 4, "data") == 0) return at + 8 + Le32(b, at + 4) <= b.size() ? "" : "the data chunk is cut";
  }
  return "no data chunk";
}

// top-level boxes that fill the file, with a moov (the index a player needs)
inline std::string Mp4(const std::string& b) {
  bool moov = false;
  std::size_t at = 0;
  while (at + 8 <= b.size()) {
    std::uint64_t size = Be(b, at, 4);
    if (size == 1 && at + 16 <= b.size()) size = Be(b, at + 8, 8);
    if (size < 8) return "a box of size < 8";
    moov = moov || b.compare(at + 4, 4, "moov") == 0;
    at += size;
  }
  if (at != b.size()) return "the boxes do not fill the file";
  return moov ? "" : "no moov box";
}

}  // namespace whole

/// Why `file` is not whole as a file of its kind (by its name), or "" when it is. A name that a
/// writer uses only while a file is unfinished is never whole.
inline std::string WhyNotWhole(const std::filesystem::path& file) {
  const std::string name = file.filename().string();
  for (const char* temporary : {".part", ".partial", ".sound.mp4", "mux.log"}) {
    if (name.find(temporary) != std::string::npos) return "a temporary name";
  }
  const std::string ext = file.extension().string();
  for (const char* kind : {".csv", ".png", ".wav", ".mp4", ".json", ".html", ".xml"}) {
    if (ext != kind) continue;
    const std::string b = ReadBytes(file);
    if (b.empty()) return "empty";
    break;
  }
  const std::string b = ReadBytes(file);
  if (ext == ".csv") return whole::Csv(b);
  if (ext == ".png") return whole::Png(b);
  if (ext == ".wav") return whole::Wav(b);
  if (ext == ".mp4") return whole::Mp4(b);
  if (ext == ".json") return nlohmann::json::accept(b) ? "" : "not JSON";
  if (ext == ".html")
    return b.size() >= 8 && b.compare(b.size() - 8, 8, "</html>\n") == 0 ? "" : "no </html> at the end";
  if (ext == ".xml") return b.size() >= 2 && b.compare(b.size() - 2, 2, ">\n") == 0 ? "" : "no closing tag at the end";
  return "";
}

/// "" when every file under `dir` is whole, else one line per file that is not.
inline std::string FilesNotWhole(const std::filesystem::path& dir) {
  std::string report;
  if (!std::filesystem::exists(dir)) return report;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir)) {
    if (!e.is_regular_file()) continue;
    if (const std::string why = WhyNotWhole(e.path()); !why.empty()) report += e.path().string() + ": " + why + "\n";
  }
  return report;
}

}  // namespace mexi::testing
