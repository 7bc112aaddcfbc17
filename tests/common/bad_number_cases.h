#pragma once
// Table cases shared by the config tests: a number that is NaN, infinite, too large for a
// double or absurdly large must be an InputError naming the file, the line and the field.
//
//   class BadX : public ::testing::TestWithParam<mexi::testing::BadNumberCase> {};
//   TEST_P(BadX, Y) { ExpectBadNumberRejected([](const std::string& text) { LoadX(text); }, "x.yaml", GetParam()); }
//   INSTANTIATE_TEST_SUITE_P(Fields, BadX, mexi::testing::BadNumbers({BadField{...}, ...}),
//                            mexi::testing::BadNumberCaseName);

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cctype>
#include <initializer_list>
#include <string>
#include <tuple>
#include <vector>

#include "common/input_error.h"

namespace mexi::testing {

inline const std::vector<const char*> kBadNumbers = {".nan", ".inf", "-.inf", "1e400", "1e308"};

struct BadField {
  const char* name;   // names the test case
  const char* yaml;   // the file; "@" stands for the bad value
  int line;           // where the error must point
  const char* field;  // named in the message
};

using BadNumberCase = std::tuple<BadField, const char*>;

/// Every field with every bad number.
inline auto BadNumbers(std::initializer_list<BadField> fields) {
  return ::testing::Combine(::testing::ValuesIn(std::vector<BadField>(fields)), ::testing::ValuesIn(kBadNumbers));
}

/// The file's text with the bad value in place of "@".
inline std::string Text(const BadNumberCase& c) {
  std::string text = std::get<0>(c).yaml;
  text.replace(text.find('@'), 1, std::get<1>(c));
  return text;
}

inline void ExpectBadNumberError(const InputError& e, const std::string& file, const BadNumberCase& c) {
  const BadField& f = std::get<0>(c);
  EXPECT_EQ(e.file(), file);
  EXPECT_EQ(e.line(), f.line) << e.what();
  EXPECT_THAT(e.message(), ::testing::HasSubstr(std::string(f.field) + ": ")) << e.what();
  EXPECT_THAT(e.message(),
              ::testing::AnyOf(::testing::HasSubstr("is not a finite number"), ::testing::HasSubstr("is outside"),
                               ::testing::HasSubstr("is not an integer")));
}

/// Runs `load` on the case's text: it must throw that InputError.
template <class Load>
void ExpectBadNumberRejected(Load load, const std::string& file, const BadNumberCase& c) {
  const std::string text = Text(c);
  try {
    load(text);
    ADD_FAILURE() << "accepted:\n" << text;
  } catch (const InputError& e) {
    ExpectBadNumberError(e, file, c);
  }
}

inline std::string BadNumberCaseName(const ::testing::TestParamInfo<BadNumberCase>& info) {
  std::string v = std::get<1>(info.param);
  for (char& ch : v) ch = std::isalnum(static_cast<unsigned char>(ch)) ? ch : '_';
  return std::string(std::get<0>(info.param).name) + "_" + v;
}

}  // namespace mexi::testing
