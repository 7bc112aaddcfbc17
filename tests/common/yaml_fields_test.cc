// The one YAML reader of the twin (common/yaml_fields.h): every bad value is an InputError
// naming the file, the line and the field, with the same wording in every config file.

#include "common/yaml_fields.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <array>
#include <cctype>
#include <functional>
#include <string>

namespace mexi {
namespace {

using ::testing::HasSubstr;

// the InputError that f throws (a default one, file "none", when it throws none)
InputError ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e;
  }
  return InputError("none", -1, "no error");
}

struct NumberCase {
  const char* what;
  const char* value;
  const char* message;
};

class BadNumberTest : public ::testing::TestWithParam<NumberCase> {};

// `x` on line 3 of a small file, read as a number in [0, 10]
TEST_P(BadNumberTest, NamesFileLineAndField) {
  const NumberCase& c = GetParam();
  const YAML::Node root = yaml::LoadText(std::string("a: 1\nb: 2\nx: ") + c.value + "\n", "t.yaml");
  const InputError e = ErrorOf([&] { yaml::NumberIn("t.yaml", root["x"], "x", 0.0, 10.0); });
  EXPECT_EQ(e.file(), "t.yaml");
  EXPECT_EQ(e.line(), 3) << e.what();
  EXPECT_THAT(e.message(), HasSubstr("x: ")) << "names the field";
  EXPECT_THAT(e.message(), HasSubstr(c.message));
  // an optional field says the same
  double v = 5.0;
  const InputError g = ErrorOf([&] { yaml::Get("t.yaml", root, "x", &v, 0.0, 10.0); });
  EXPECT_EQ(g.what(), std::string(e.what()));
  EXPECT_EQ(v, 5.0);
}

INSTANTIATE_TEST_SUITE_P(Values, BadNumberTest,
                         ::testing::Values(NumberCase{"nan", ".nan", "'.nan' is not a finite number"},
                                           NumberCase{"NaN", ".NaN", "is not a finite number"},
                                           NumberCase{"inf", ".inf", "'.inf' is not a finite number"},
                                           NumberCase{"minus_inf", "-.inf", "is not a finite number"},
                                           NumberCase{"plus_inf", "+.inf", "is not a finite number"},
                                           NumberCase{"overflow", "1e400", "'1e400' is not a finite number"},
                                           NumberCase{"minus_overflow", "-1e400", "is not a finite number"},
                                           NumberCase{"c_nan", "nan", "is not a finite number"},
                                           NumberCase{"huge", "1e308", "1e308 is outside [0, 10]"},
                                           NumberCase{"negative", "-0.5", "-0.5 is outside [0, 10]"},
                                           NumberCase{"text", "ten", "'ten' is not a number"},
                                           NumberCase{"list", "[1, 2]", "expected a number"},
                                           NumberCase{"map", "{v: 1}", "expected a number"},
                                           NumberCase{"null", "~", "expected a number"}),
                         [](const auto& info) { return std::string(info.param.what); });

TEST(YamlFieldsTest, IntegersAreWholeNumbersInRange) {
  const YAML::Node root = yaml::LoadText("a: 3\nb: 1.5\nc: .nan\nd: 1e3\ne: 99999999999999999999\nf: 12\n", "i.yaml");
  EXPECT_EQ(yaml::Integer("i.yaml", root["a"], "a", 0, 5), 3);
  for (const char* key : {"b", "c", "d", "e"}) {
    const InputError e = ErrorOf([&] { yaml::Integer("i.yaml", root[key], key, 0, 5); });
    EXPECT_THAT(e.message(), HasSubstr(std::string(key) + ": '")) << e.what();
    EXPECT_THAT(e.message(), HasSubstr("is not an integer")) << e.what();
  }
  const InputError e = ErrorOf([&] { yaml::Integer("i.yaml", root["f"], "f", 0, 5); });
  EXPECT_EQ(e.line(), 6);
  EXPECT_THAT(e.message(), HasSubstr("f: 12 is outside [0, 5]"));
}

TEST(YamlFieldsTest, UnknownAndMissingFields) {
  const YAML::Node root = yaml::LoadText("name: a\nsped: 2\nempty:\n", "k.yaml");
  InputError e = ErrorOf([&] { yaml::CheckKeys("k.yaml", root, "thing", {"name", "speed", "empty"}); });
  EXPECT_EQ(e.line(), 2);
  EXPECT_THAT(e.message(), HasSubstr("thing: unknown field 'sped' (expected one of: name, speed, empty)"));
  // two lists of known keys (a behaviour's common keys and its own)
  const std::array<std::string_view, 1> common{"name"};
  const std::array<std::string_view, 2> own{"sped", "empty"};
  EXPECT_NO_THROW(yaml::CheckKeys("k.yaml", root, "thing", common, own));
  // absent and null are both missing, at the map's line
  e = ErrorOf([&] { yaml::Require("k.yaml", root, "speed", "thing"); });
  EXPECT_EQ(e.line(), 1);
  EXPECT_THAT(e.message(), HasSubstr("thing: missing field 'speed'"));
  e = ErrorOf([&] { yaml::Require("k.yaml", root, "empty", "thing"); });
  EXPECT_THAT(e.message(), HasSubstr("missing field 'empty'"));
  // a key that is no plain name is an InputError, never a yaml-cpp exception
  const YAML::Node odd = yaml::LoadText("a: 1\n{b: 1}: 2\n", "k.yaml");
  e = ErrorOf([&] { yaml::CheckKeys("k.yaml", odd, "thing", {"a"}); });
  EXPECT_EQ(e.line(), 2);
  EXPECT_THAT(e.message(), HasSubstr("a key must be a plain name"));
  e = ErrorOf([&] { yaml::CheckKeys("k.yaml", root["name"], "thing", {"a"}); });
  EXPECT_THAT(e.message(), HasSubstr("thing: expected a mapping"));
}

TEST(YamlFieldsTest, OptionalFieldsKeepTheirDefaultWhenAbsent) {
  const YAML::Node root = yaml::LoadText("v: 0.5\nn: 7\nb: true\ns: hi\nrgb: [1, 2, 3]\n", "o.yaml");
  double v = 1.0, w = 2.0;
  int n = 0, m = 4;
  bool b = false;
  std::string s, t = "keep";
  std::array<int, 3> rgb{};
  EXPECT_TRUE(yaml::Get("o.yaml", root, "v", &v, 0.0, 1.0));
  EXPECT_FALSE(yaml::Get("o.yaml", root, "w", &w, 0.0, 1.0));
  EXPECT_TRUE(yaml::Get("o.yaml", root, "n", &n, 0, 10));
  EXPECT_FALSE(yaml::Get("o.yaml", root, "m", &m, 0, 10));
  EXPECT_TRUE(yaml::Get("o.yaml", root, "b", &b));
  EXPECT_TRUE(yaml::Get("o.yaml", root, "s", &s));
  EXPECT_FALSE(yaml::Get("o.yaml", root, "t", &t));
  EXPECT_TRUE(yaml::Get("o.yaml", root, "rgb", &rgb, 0, 255));
  EXPECT_EQ(v, 0.5);
  EXPECT_EQ(w, 2.0);
  EXPECT_EQ(n, 7);
  EXPECT_EQ(m, 4);
  EXPECT_TRUE(b);
  EXPECT_EQ(s, "hi");
  EXPECT_EQ(t, "keep");
  EXPECT_EQ(rgb, (std::array<int, 3>{1, 2, 3}));
}

TEST(YamlFieldsTest, ListsOfNumbersAndNames) {
  const YAML::Node root = yaml::LoadText("a: [1, .nan, 3]\nb: [1, 2.5]\nc: [x, [y]]\nd: []\n", "l.yaml");
  InputError e = ErrorOf([&] { yaml::Vector<std::array<double, 3>>("l.yaml", root["a"], "a", 3, 0, 10); });
  EXPECT_EQ(e.line(), 1);
  EXPECT_THAT(e.message(), HasSubstr("a: '.nan' is not a finite number"));
  e = ErrorOf([&] { yaml::Vector<std::array<double, 3>>("l.yaml", root["b"], "b", 3, 0, 10); });
  EXPECT_THAT(e.message(), HasSubstr("b: expected a list of 3 numbers"));
  // integral elements read whole numbers
  e = ErrorOf([&] { yaml::Vector<std::array<int, 2>>("l.yaml", root["b"], "b", 2, 0, 10); });
  EXPECT_THAT(e.message(), HasSubstr("b: '2.5' is not an integer"));
  e = ErrorOf([&] { yaml::Strings("l.yaml", root["c"], "c"); });
  EXPECT_EQ(e.line(), 3);
  EXPECT_THAT(e.message(), HasSubstr("c: expected a list of names"));
  e = ErrorOf([&] { yaml::List("l.yaml", root["d"], "d", 1); });
  EXPECT_EQ(e.line(), 4);
  EXPECT_THAT(e.message(), HasSubstr("d: expected a non-empty list"));
}

TEST(YamlFieldsTest, FilesThatAreNoYaml) {
  EXPECT_THAT(ErrorOf([] { yaml::LoadText("", "e.yaml"); }).message(), HasSubstr("the file is empty"));
  EXPECT_THAT(ErrorOf([] { yaml::LoadText(std::string("a: 1\0", 5), "e.yaml"); }).message(),
              HasSubstr("not a text file"));
  const InputError e = ErrorOf([] { yaml::LoadText("a: 1\nb: [1, 2\nc: 3\n", "e.yaml"); });
  EXPECT_GE(e.line(), 2);
  EXPECT_THAT(e.message(), HasSubstr("YAML syntax error"));
  const InputError missing = ErrorOf([] { yaml::LoadFile("/nonexistent/x.yaml"); });
  EXPECT_EQ(missing.file(), "/nonexistent/x.yaml");
  EXPECT_EQ(missing.line(), 0);
}

}  // namespace
}  // namespace mexi
