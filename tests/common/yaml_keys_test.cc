// Key tables (common/yaml_keys.h): one table is both a mapping's allowed keys and its reader,
// with the same errors as CheckKeys, Require and the value readers.

#include "common/yaml_keys.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <array>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace mexi {
namespace {

using ::testing::HasSubstr;

InputError KeysErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e;
  }
  return InputError("none", -1, "no error");
}

struct KeyedThing {
  double speed_m_s = 1.0;
  int count = 3;
  bool on = false;
  std::string name = "keep";
  std::vector<std::string> tags;
  std::array<int, 3> rgb{};
  std::optional<double> limit_rad;
  std::optional<YAML::Node> raw;
};

std::vector<yaml::Key<KeyedThing>> ThingKeys() {
  return {yaml::Required("name", &KeyedThing::name),
          yaml::Optional("speed_m_s", &KeyedThing::speed_m_s, 0.0, 10.0),
          yaml::Optional("count", &KeyedThing::count, 0, 5),
          yaml::Optional("on", &KeyedThing::on),
          yaml::Optional("tags", &KeyedThing::tags),
          yaml::Optional("rgb", &KeyedThing::rgb, 0, 255),
          yaml::Optional("limit_rad", &KeyedThing::limit_rad, -1.0, 1.0),
          yaml::Optional("raw", &KeyedThing::raw)};
}

KeyedThing ReadKeyedThing(const std::string& text) {
  const YAML::Node root = yaml::LoadText(text, "t.yaml");
  KeyedThing t;
  yaml::Read({"t.yaml", root, "thing"}, ThingKeys(), &t);
  return t;
}

TEST(YamlKeysTest, ReadsEachMemberByItsType) {
  const KeyedThing t =
      ReadKeyedThing("name: a\nspeed_m_s: 2.5\ncount: 4\non: true\ntags: [x, y]\nrgb: [1, 2, 3]\nlimit_rad: 0.5\n");
  EXPECT_EQ(t.name, "a");
  EXPECT_EQ(t.speed_m_s, 2.5);
  EXPECT_EQ(t.count, 4);
  EXPECT_TRUE(t.on);
  EXPECT_EQ(t.tags, (std::vector<std::string>{"x", "y"}));
  EXPECT_EQ(t.rgb, (std::array<int, 3>{1, 2, 3}));
  EXPECT_EQ(t.limit_rad, 0.5);
  EXPECT_FALSE(t.raw.has_value());
}

TEST(YamlKeysTest, AbsentOptionalKeysKeepTheirValue) {
  const KeyedThing t = ReadKeyedThing("name: a\nraw: {any: thing}\n");
  EXPECT_EQ(t.speed_m_s, 1.0);
  EXPECT_EQ(t.count, 3);
  EXPECT_FALSE(t.limit_rad.has_value());
  ASSERT_TRUE(t.raw.has_value());
  EXPECT_TRUE(t.raw->IsMap());
}

TEST(YamlKeysTest, ErrorsAreThoseOfCheckKeysRequireAndTheValueReaders) {
  // unknown keys: the table's keys, in its order
  InputError e = KeysErrorOf([] { ReadKeyedThing("name: a\nsped: 2\n"); });
  EXPECT_EQ(e.line(), 2);
  EXPECT_THAT(e.message(), HasSubstr("thing: unknown field 'sped' (expected one of: name, speed_m_s, count, on, tags, "
                                     "rgb, limit_rad, raw)"));
  // absent or null required keys: missing, at the map's line
  e = KeysErrorOf([] { ReadKeyedThing("\ncount: 1\n"); });
  EXPECT_EQ(e.line(), 2);
  EXPECT_THAT(e.message(), HasSubstr("thing: missing field 'name'"));
  e = KeysErrorOf([] { ReadKeyedThing("name: ~\n"); });
  EXPECT_THAT(e.message(), HasSubstr("thing: missing field 'name'"));
  // a bad value names its key, at its line; a null optional one is a bad value
  e = KeysErrorOf([] { ReadKeyedThing("name: a\nspeed_m_s: .nan\n"); });
  EXPECT_EQ(e.line(), 2);
  EXPECT_THAT(e.message(), HasSubstr("speed_m_s: '.nan' is not a finite number"));
  e = KeysErrorOf([] { ReadKeyedThing("name: a\ncount: 1.5\n"); });
  EXPECT_THAT(e.message(), HasSubstr("count: '1.5' is not an integer"));
  e = KeysErrorOf([] { ReadKeyedThing("name: a\nlimit_rad: ~\n"); });
  EXPECT_THAT(e.message(), HasSubstr("limit_rad: expected a number"));
  e = KeysErrorOf([] { ReadKeyedThing("[1, 2]\n"); });
  EXPECT_THAT(e.message(), HasSubstr("thing: expected a mapping"));
}

TEST(YamlKeysTest, LabelsWhereAndReadOrder) {
  const YAML::Node root = yaml::LoadText("b: 1\na: 2\nc: x\n", "o.yaml");
  std::vector<std::string> order;
  const auto note = [&order](const yaml::Slot& s, KeyedThing*) { order.push_back(s.what); };
  const yaml::Key<KeyedThing> keys[] = {yaml::Last(yaml::Optional<KeyedThing>("a", note)),
                                        yaml::Optional<KeyedThing>("b", note), yaml::Always<KeyedThing>("d", note),
                                        yaml::Optional<KeyedThing>("c", note, "the c")};
  KeyedThing t;
  yaml::Read({"o.yaml", root, "o", "o."}, keys, &t);
  // table order, Last ones after the rest; an Always key's reader runs when it is absent too
  EXPECT_EQ(order, (std::vector<std::string>{"o.b", "o.d", "the c", "o.a"}));
  // an Always reader asks for its key when it needs it
  const yaml::Key<KeyedThing> need[] = {
      yaml::Always<KeyedThing>("d", [](const yaml::Slot& s, KeyedThing*) { s.Require("o d"); })};
  const InputError e = KeysErrorOf([&] { yaml::Read({"o.yaml", root, "o"}, need, &t); });
  EXPECT_THAT(e.message(), HasSubstr("unknown field 'b'"));
  const YAML::Node empty = yaml::LoadText("{}\n", "o.yaml");
  const InputError m = KeysErrorOf([&] { yaml::Read({"o.yaml", empty, "o"}, need, &t); });
  EXPECT_THAT(m.message(), HasSubstr("o d: missing field 'd'"));
}

}  // namespace
}  // namespace mexi
