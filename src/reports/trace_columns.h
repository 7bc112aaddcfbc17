#pragma once
// A run's trace.csv read back for the report pages, and the compact form the pages get it in:
// each column as little-endian binary in base64, decoded into a typed array by the page, so that
// a 40 s run's 133 columns are about 1 MB and not many MB of inline CSV text (docs/report.md).

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace mexi {

struct TraceColumns {
  std::vector<std::string> names;
  std::vector<std::vector<double>> values;  // one per name, one value per tick; an empty cell NaN
  int stride = 1;                           // every stride-th tick of the file was kept

  int rows() const { return values.empty() ? 0 : static_cast<int>(values[0].size()); }
};

/// trace.csv (a header line, then one row per tick), every `stride`-th row; nullopt when the file
/// is missing or has no header. A row with too few cells ends the table (a run cut short).
std::optional<TraceColumns> ReadTraceCsv(const std::filesystem::path& file, int stride = 1);

/// trace.csv thinned to every n-th row where it has more than `max_values` numbers (a long run:
/// the page stays small enough to open).
std::optional<TraceColumns> ReadTraceCsvAtMost(const std::filesystem::path& file, long max_values);

/// The stride that keeps at most `max_values` numbers of a trace of `rows` x `columns`.
int StrideFor(long rows, long columns, long max_values);

enum class TracePrecision {
  kExact,    // a column is float32 where every value survives it, float64 otherwise
  kFloat32,  // every column but the time float32 (the batch's overlay: about 7 digits)
};

/// {"rows", "stride", "columns": [{"name", "type": "f32" | "f64" | "const", "data": base64 | "value"}]}.
/// A column with a single value throughout is "const" (null for all empty).
nlohmann::json EncodeTrace(const TraceColumns& trace, TracePrecision precision);

/// RFC 4648 base64 with padding.
std::string Base64(const void* data, std::size_t size);

}  // namespace mexi
