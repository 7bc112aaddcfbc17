#include "reports/trace_columns.h"

#include <algorithm>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <string_view>

namespace mexi {

namespace {
static_assert(std::endian::native == std::endian::little, "the pages read the columns as little-endian");

std::vector<std::string_view> SplitCells(std::string_view line) {
  std::vector<std::string_view> cells;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    cells.push_back(line.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start));
    if (comma == std::string_view::npos) return cells;
    start = comma + 1;
  }
}

double ParseCell(std::string_view cell) {
  double v = std::numeric_limits<double>::quiet_NaN();
  if (!cell.empty() && cell.back() == '\r') cell.remove_suffix(1);
  std::from_chars(cell.data(), cell.data() + cell.size(), v);
  return v;
}

bool SameValue(double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); }

bool IsConstant(const std::vector<double>& column) {
  for (const double v : column) {
    if (!SameValue(v, column.front())) return false;
  }
  return true;
}

bool SurvivesFloat32(const std::vector<double>& column) {
  for (const double v : column) {
    if (!std::isnan(v) && static_cast<double>(static_cast<float>(v)) != v) return false;
  }
  return true;
}

nlohmann::json Column(const std::string& name, const std::vector<double>& values, bool float32) {
  if (values.empty() || IsConstant(values)) {
    const double v = values.empty() ? std::nan("") : values.front();
    return {{"name", name}, {"type", "const"}, {"value", std::isnan(v) ? nlohmann::json() : nlohmann::json(v)}};
  }
  if (float32) {
    std::vector<float> narrow(values.begin(), values.end());
    return {{"name", name}, {"type", "f32"}, {"data", Base64(narrow.data(), narrow.size() * sizeof(float))}};
  }
  return {{"name", name}, {"type", "f64"}, {"data", Base64(values.data(), values.size() * sizeof(double))}};
}
}  // namespace

std::optional<TraceColumns> ReadTraceCsv(const std::filesystem::path& file, int stride) {
  std::ifstream in(file);
  std::string line;
  if (!in || !std::getline(in, line) || line.empty()) return std::nullopt;
  if (line.back() == '\r') line.pop_back();
  TraceColumns trace;
  trace.stride = std::max(stride, 1);
  for (const auto name : SplitCells(line)) trace.names.emplace_back(name);
  trace.values.resize(trace.names.size());
  for (long row = 0; std::getline(in, line); ++row) {
    if (row % trace.stride != 0) continue;
    const std::vector<std::string_view> cells = SplitCells(line);
    if (cells.size() != trace.names.size()) break;
    for (std::size_t c = 0; c < cells.size(); ++c) trace.values[c].push_back(ParseCell(cells[c]));
  }
  return trace;
}

std::optional<TraceColumns> ReadTraceCsvAtMost(const std::filesystem::path& file, long max_values) {
  std::ifstream in(file);
  std::string header;
  if (!in || !std::getline(in, header)) return std::nullopt;
  const long rows = std::count(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>(), '\n');
  const long columns = std::count(header.begin(), header.end(), ',') + 1;
  return ReadTraceCsv(file, StrideFor(rows, columns, max_values));
}

int StrideFor(long rows, long columns, long max_values) {
  if (rows <= 0 || columns <= 0 || rows * columns <= max_values) return 1;
  return static_cast<int>((rows * columns + max_values - 1) / max_values);
}

nlohmann::json EncodeTrace(const TraceColumns& trace, TracePrecision precision) {
  nlohmann::json columns = nlohmann::json::array();
  for (std::size_t c = 0; c < trace.names.size(); ++c) {
    const auto& values = trace.values[c];
    const bool float32 = (precision == TracePrecision::kFloat32 && trace.names[c] != "t") || SurvivesFloat32(values);
    columns.push_back(Column(trace.names[c], values, float32));
  }
  return {{"rows", trace.rows()}, {"stride", trace.stride}, {"columns", std::move(columns)}};
}

std::string Base64(const void* data, std::size_t size) {
  static constexpr char kDigits[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  const auto* bytes = static_cast<const std::uint8_t*>(data);
  std::string out;
  out.reserve((size + 2) / 3 * 4);
  for (std::size_t i = 0; i < size; i += 3) {
    const std::uint32_t n = bytes[i] << 16 | (i + 1 < size ? bytes[i + 1] << 8 : 0) | (i + 2 < size ? bytes[i + 2] : 0);
    out += kDigits[n >> 18 & 63];
    out += kDigits[n >> 12 & 63];
    out += i + 1 < size ? kDigits[n >> 6 & 63] : '=';
    out += i + 2 < size ? kDigits[n & 63] : '=';
  }
  return out;
}

}  // namespace mexi
