#include "outputs/trace.h"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <stdexcept>

#include "common/input_error.h"

namespace mexi {

int Trace::AddColumn(const std::string& name) {
  if (rows_ > 0 || file_ != nullptr) throw std::logic_error("Trace: columns must be declared before the first row");
  if (index_.count(name)) throw std::logic_error("Trace: duplicate column " + name);
  index_[name] = static_cast<int>(names_.size());
  names_.push_back(name);
  values_.emplace_back();
  kept_.push_back(true);
  row_.push_back(std::numeric_limits<double>::quiet_NaN());
  return static_cast<int>(names_.size()) - 1;
}

int Trace::ColumnIndex(const std::string& name) const {
  const auto it = index_.find(name);
  return it == index_.end() ? -1 : it->second;
}

void Trace::KeepInMemoryOnly(const std::vector<std::string>& names) {
  if (rows_ > 0) throw std::logic_error("Trace: choose the columns kept before the first row");
  kept_.assign(names_.size(), false);
  for (const auto& n : names) {
    if (const int i = ColumnIndex(n); i >= 0) kept_[i] = true;
  }
}

void Trace::ReserveRows(std::size_t rows) {
  for (std::size_t i = 0; i < values_.size(); ++i) {
    if (kept_[i]) values_[i].reserve(rows);
  }
}

std::size_t Trace::InMemoryBytes() const {
  std::size_t bytes = 0;
  for (const auto& column : values_) bytes += column.size() * sizeof(double);
  return bytes;
}

const std::vector<double>& Trace::Column(int index) const {
  if (!kept_[index]) throw std::logic_error("Trace: column " + names_[index] + " is only in the file");
  return values_[index];
}

const std::vector<double>& Trace::Column(const std::string& name) const {
  const int i = ColumnIndex(name);
  if (i < 0) throw std::out_of_range("Trace: no column " + name);
  return Column(i);
}

void Trace::OpenFile(const std::string& path) {
  auto file = std::make_unique<StreamedFile>(path);
  std::string header;
  for (const auto& n : names_) header += (header.empty() ? "" : ",") + n;
  // a file without its header is no trace: one that cannot be written is removed, not kept
  file->Append(header + "\n");
  file_ = std::move(file);
}

void Trace::CommitRow() {
  line_.clear();
  for (std::size_t c = 0; c < row_.size(); ++c) {
    if (c) line_ += ',';
    // shortest text that reads back to the same double: traces compare bit for bit
    if (!std::isnan(row_[c])) fmt::format_to(std::back_inserter(line_), "{}", row_[c]);
  }
  if (file_ != nullptr) {
    line_ += '\n';
    // row by row, unbuffered: a run that is killed keeps every tick it finished; a row that
    // cannot be written is not kept (the file keeps whole rows) and ends the run
    file_->Append(line_);
  }
  for (std::size_t c = 0; c < row_.size(); ++c) {
    if (kept_[c]) values_[c].push_back(row_[c]);
    row_[c] = std::numeric_limits<double>::quiet_NaN();
  }
  ++rows_;
}

void Trace::Close() {
  if (file_ == nullptr || !file_->open()) return;
  file_->Commit();
}

void Trace::Discard() {
  if (file_ != nullptr) file_->Discard();
}

Trace::~Trace() {
  // a trace nobody closed keeps its rows (a run that threw): whole rows under the final name
  try {
    Close();
  } catch (const WriteError&) {
  }
}

}  // namespace mexi
