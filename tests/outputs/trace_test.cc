#include "outputs/trace.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace mexi {
namespace {

std::string ReadAll(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(TraceTest, StreamsRowsAndRenamesWhenClosed) {
  const std::string path = (std::filesystem::temp_directory_path() / "mexi_trace_test.csv").string();
  std::filesystem::remove(path);
  Trace trace;
  const int t = trace.AddColumn("t");
  const int x = trace.AddColumn("x");
  trace.OpenFile(path);
  trace.Set(t, 0.0);
  trace.Set(x, 0.1);
  trace.CommitRow();
  trace.Set(t, 0.04);  // x left unset: an empty cell, NaN in memory
  trace.CommitRow();
  EXPECT_FALSE(std::filesystem::exists(path)) << "only the .part file exists while running";
  EXPECT_TRUE(std::filesystem::exists(path + ".part"));
  trace.Close();
  EXPECT_EQ(ReadAll(path), "t,x\n0,0.1\n0.04,\n");
  EXPECT_EQ(trace.rows(), 2u);
  EXPECT_TRUE(std::isnan(trace.Column("x")[1]));
  EXPECT_EQ(trace.ColumnIndex("y"), -1);
}

TEST(TraceTest, NumbersRoundTripExactly) {
  const std::string path = (std::filesystem::temp_directory_path() / "mexi_trace_exact.csv").string();
  Trace trace;
  const int v = trace.AddColumn("v");
  trace.OpenFile(path);
  const double value = 0.1 + 0.2;  // not 0.3
  trace.Set(v, value);
  trace.CommitRow();
  trace.Close();
  const std::string text = ReadAll(path);
  EXPECT_EQ(std::stod(text.substr(2)), value);
}

TEST(TraceTest, KeptColumnsGrowInPlaceAndCountTheirBytes) {
  Trace trace;
  const int t = trace.AddColumn("t");
  const int x = trace.AddColumn("x");
  trace.AddColumn("file_only");
  trace.KeepInMemoryOnly({"t", "x"});
  trace.ReserveRows(1000);
  trace.Set(t, 0.0);
  trace.CommitRow();
  const double* t_data = trace.Column(t).data();
  for (int k = 1; k < 1000; ++k) {
    trace.Set(t, 0.04 * k);
    trace.Set(x, k);
    trace.CommitRow();
  }
  EXPECT_EQ(trace.Column(t).data(), t_data) << "reserved: no reallocation in 1000 rows";
  EXPECT_EQ(trace.InMemoryBytes(), 2u * 1000u * sizeof(double)) << "two kept columns; the third is only in the file";
  EXPECT_THROW(trace.Column("file_only"), std::logic_error);
}

TEST(TraceTest, ColumnsOnlyBeforeRows) {
  Trace trace;
  trace.AddColumn("t");
  trace.CommitRow();
  EXPECT_THROW(trace.AddColumn("late"), std::logic_error);
  Trace other;
  other.AddColumn("a");
  EXPECT_THROW(other.AddColumn("a"), std::logic_error);
}

}  // namespace
}  // namespace mexi
