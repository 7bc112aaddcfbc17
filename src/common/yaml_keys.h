#pragma once
// Key tables: each YAML mapping is read through one table of yaml::Key<T>, which is both the
// list of keys the mapping may have and how each is read into a T, so that every key is named
// once. yaml::Read refuses a key not in the table (CheckKeys' message, the keys listed in the
// table's order), then reads the keys in that order: an optional one is kept when absent, a
// required one is "<where>: missing field 'key'" when absent or null.
//
//   const yaml::Key<Keyframe> keys[] = {yaml::Required("t", &Keyframe::t_s, 0.0, 60.0, "keyframe t"),
//                                       yaml::Optional("yaw", &Keyframe::yaw_rad, -10.0, 10.0)};
//   yaml::Read({file, node, "keyframe"}, keys, &keyframe);
//
// A member's type says how it is read (types, not strings): a number or whole number within
// [lo, hi], a fixed-size list of them (std::array, Eigen), true/false, a text, a list of names,
// the node itself (std::optional<YAML::Node>: present or not), or std::optional of one of
// these. Anything else is a reader of its own:
//
//   yaml::Optional<ActorSpec>("interpolation", [](const yaml::Slot& s, ActorSpec* a) { ... })
//
// yaml::Always(key, reader) is a reader that also sees the key absent (s.value undefined): a
// default that depends on other keys, a key required in some cases only, a check of two keys;
// yaml::Last(key) is read after the table's other keys.

#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <tuple>
#include <type_traits>
#include <vector>

#include "common/yaml_fields.h"

namespace mexi::yaml {

/// A mapping to read, as errors name it.
struct Map {
  const std::string& file;
  const YAML::Node& node;
  std::string_view where;              // "keyframe", "emotions.happy"
  std::string_view label_prefix = {};  // before a key in value errors ("mouth." names "mouth.gate_rms")
};

/// One key of a mapping, as its reader gets it.
struct Slot {
  const std::string& file;
  const YAML::Node& map;  // the mapping
  std::string_view where;
  std::string_view key;
  std::string what;  // the field as value errors name it
  YAML::Node value;  // undefined when absent (only an Always reader sees that)

  /// The value; absent or null: "<where>: missing field '<key>'" at the map's line, where
  /// being the mapping's unless given.
  YAML::Node Require(std::string_view other_where = {}) const;
};

enum class Presence { kOptional, kRequired, kAlways };

template <typename T>
using KeyReader = std::function<void(const Slot&, T*)>;

/// One key of a mapping and how it is read into a T.
template <typename T>
struct Key {
  std::string_view name;
  KeyReader<T> read;
  Presence presence = Presence::kOptional;
  std::string_view what = {};  // the field in value errors; the map's label_prefix + name when empty
  bool last = false;           // read after the table's other keys (Last)
};

namespace internal {
template <typename M>
struct IsOptional : std::false_type {};
template <typename M>
struct IsOptional<std::optional<M>> : std::true_type {};

template <typename V>
constexpr int SizeOf() {
  if constexpr (requires { V::SizeAtCompileTime; }) {
    return static_cast<int>(V::SizeAtCompileTime);  // Eigen's fixed-size vectors
  } else {
    return static_cast<int>(std::tuple_size_v<V>);
  }
}

/// The slot of `key` in `map`; nullopt when an optional key is absent.
std::optional<Slot> SlotOf(const Map& map, std::string_view key, Presence presence, std::string_view what);
}  // namespace internal

/// A value within [lo, hi]: a number, a whole number (integral M), a fixed-size list of them.
template <typename M, typename L, typename H>
M Value(const std::string& file, const YAML::Node& node, std::string_view what, L lo, H hi) {
  if constexpr (internal::IsOptional<M>::value) {
    return Value<typename M::value_type>(file, node, what, lo, hi);
  } else if constexpr (std::is_floating_point_v<M>) {
    return static_cast<M>(NumberIn(file, node, what, static_cast<double>(lo), static_cast<double>(hi)));
  } else if constexpr (std::is_integral_v<M>) {
    return static_cast<M>(Integer(file, node, what, static_cast<long long>(lo), static_cast<long long>(hi)));
  } else {
    return Vector<M>(file, node, what, internal::SizeOf<M>(), static_cast<double>(lo), static_cast<double>(hi));
  }
}

/// A value without a range: true/false, a text, a list of names, or the node itself (a key
/// whose meaning depends on others, read once they are known).
template <typename M>
M Value(const std::string& file, const YAML::Node& node, std::string_view what) {
  if constexpr (internal::IsOptional<M>::value) {
    return Value<typename M::value_type>(file, node, what);
  } else if constexpr (std::is_same_v<M, YAML::Node>) {
    return node;
  } else if constexpr (std::is_same_v<M, bool>) {
    return Bool(file, node, what);
  } else if constexpr (std::is_same_v<M, std::string>) {
    return String(file, node, what);
  } else {
    static_assert(std::is_same_v<M, std::vector<std::string>>, "no reader for this type: give one");
    return Strings(file, node, what);
  }
}

/// Reads the value into out->*member.
template <typename T, typename M, typename L, typename H>
KeyReader<T> Into(M T::*member, L lo, H hi) {
  return [member, lo, hi](const Slot& s, T* out) { out->*member = Value<M>(s.file, s.value, s.what, lo, hi); };
}
template <typename T, typename M>
KeyReader<T> Into(M T::*member) {
  return [member](const Slot& s, T* out) { out->*member = Value<M>(s.file, s.value, s.what); };
}

// an optional key: read when present, kept as it is when absent
template <typename T>
Key<T> Optional(std::string_view key, KeyReader<T> read, std::string_view what = {}) {
  return {key, std::move(read), Presence::kOptional, what};
}
template <typename T, typename M, typename L, typename H>
Key<T> Optional(std::string_view key, M T::*member, L lo, H hi, std::string_view what = {}) {
  return Optional<T>(key, Into(member, lo, hi), what);
}
template <typename T, typename M>
Key<T> Optional(std::string_view key, M T::*member, std::string_view what = {}) {
  return Optional<T>(key, Into(member), what);
}

// a required key: absent or null is "<where>: missing field 'key'"
template <typename T>
Key<T> Required(std::string_view key, KeyReader<T> read, std::string_view what = {}) {
  return {key, std::move(read), Presence::kRequired, what};
}
template <typename T, typename M, typename L, typename H>
Key<T> Required(std::string_view key, M T::*member, L lo, H hi, std::string_view what = {}) {
  return Required<T>(key, Into(member, lo, hi), what);
}
template <typename T, typename M>
Key<T> Required(std::string_view key, M T::*member, std::string_view what = {}) {
  return Required<T>(key, Into(member), what);
}

/// A key whose reader runs whether it is there or not (s.value undefined when absent).
template <typename T>
Key<T> Always(std::string_view key, KeyReader<T> read, std::string_view what = {}) {
  return {key, std::move(read), Presence::kAlways, what};
}

/// The key, read after all the others of its table (a nested list whose faults are reported
/// after those of its siblings), though listed in its place.
template <typename T>
Key<T> Last(Key<T> key) {
  key.last = true;
  return key;
}

/// A table's keys, in its order (for CheckKeys over several tables).
template <typename Keys>
std::vector<std::string_view> Names(const Keys& keys) {
  std::vector<std::string_view> names;
  for (const auto& k : keys) names.push_back(k.name);
  return names;
}

/// Reads every key of the table, in its order (Last ones after the rest), without refusing
/// others (the caller does).
template <typename T>
void ReadKeys(const Map& map, std::type_identity_t<std::span<const Key<T>>> keys, T* out) {
  for (const bool last : {false, true}) {
    for (const Key<T>& k : keys) {
      if (k.last != last) continue;
      if (const std::optional<Slot> slot = internal::SlotOf(map, k.name, k.presence, k.what)) k.read(*slot, out);
    }
  }
}

/// Refuses a node that is no mapping and every key not in the table, then reads the table.
template <typename T>
void Read(const Map& map, std::type_identity_t<std::span<const Key<T>>> keys, T* out) {
  CheckKeys(map.file, map.node, map.where, Names(keys));
  ReadKeys(map, keys, out);
}

}  // namespace mexi::yaml
