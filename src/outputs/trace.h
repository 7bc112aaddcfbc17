#pragma once
// The run's trace (SPEC §8): one row per 25 Hz tick, one column per signal. Columns are
// declared before the first row; rows are streamed to `<path>.part` as they come and the file
// is renamed to its final name when the run ends, so a crash leaves a valid prefix.

#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "common/whole_file.h"

namespace mexi {

class Trace {
 public:
  Trace() = default;
  Trace(Trace&&) noexcept = default;  // the file moves with it (a trace is not copied)
  Trace& operator=(Trace&&) = delete;
  Trace(const Trace&) = delete;
  Trace& operator=(const Trace&) = delete;

  /// Declares a column and returns its index. Only before the first row.
  int AddColumn(const std::string& name);
  int ColumnIndex(const std::string& name) const;  // -1 when unknown
  const std::vector<std::string>& columns() const { return names_; }

  /// Keeps only these columns in memory (for expectations and plots; unknown names are
  /// ignored); every column still goes to the file. Long runs stay flat in memory this way.
  /// Only before the first row; by default every column is kept.
  void KeepInMemoryOnly(const std::vector<std::string>& names);
  /// Room for `rows` rows in the kept columns, so that a long run's columns grow in place
  /// (no copies, no freed blocks left behind in the heap).
  void ReserveRows(std::size_t rows);

  /// Opens `<path>.part` for streaming and writes the header. @throws WriteError when it cannot
  /// be written (no file is left then, and the trace has none).
  void OpenFile(const std::string& path);
  /// The row being filled (all NaN at start).
  void Set(int column, double value) { row_[column] = value; }
  /// Ends the row: appends it to the file and keeps it in memory. @throws WriteError when the
  /// row cannot be written; it is then neither in the file nor in memory.
  void CommitRow();
  /// Flushes (fsync) and renames `<path>.part` to `<path>`. Safe to call twice. @throws
  /// WriteError (the partial file is removed then).
  void Close();
  /// Removes `<path>.part` (a trace that must not be left).
  void Discard();
  ~Trace();

  std::size_t rows() const { return rows_; }
  /// Bytes of the values kept in memory (the columns of KeepInMemoryOnly; the rest is only in
  /// the file): what a long run's memory grows by, by design.
  std::size_t InMemoryBytes() const;
  /// A column's values. @throws std::logic_error for a column not kept in memory.
  const std::vector<double>& Column(int index) const;
  const std::vector<double>& Column(const std::string& name) const;

 private:
  std::vector<std::string> names_;
  std::unordered_map<std::string, int> index_;
  std::vector<std::vector<double>> values_;  // column-major, for expectations and plots
  std::vector<bool> kept_;                   // which columns values_ holds
  std::size_t rows_ = 0;
  std::vector<double> row_;
  std::unique_ptr<StreamedFile> file_;
  std::string line_;  // reused per row
};

}  // namespace mexi
