#pragma once
// Shared checks for scene readers: each reads one key and fails with the scene file, the key
// and the rule it broke ("must be > 0 and finite (got -1)").
#include <algorithm>
#include <initializer_list>
#include <utility>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <span>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "scene/scene_config.hpp"
#include "scene/scene_document.hpp"

namespace sphst::scene_checks {

template <class T>
std::string to_text(const T& value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

inline std::string key_in(std::string_view table, std::string_view key) {
  return std::string(table) + "." + std::string(key);
}

// Returns value, or throws "<rule> (got <value>)" for key unless ok.
template <class T>
T checked(const SceneDocument& doc, std::string_view key, T value, bool ok, const std::string& rule) {
  if (!ok) doc.fail(key, rule + " (got " + to_text(value) + ")");
  return value;
}

// The value of key; required unless a fallback is given.
template <class T>
T read(SceneDocument& doc, std::string_view key, const std::optional<T>& fallback = {}) {
  return fallback ? doc.get_or<T>(key, *fallback) : doc.get<T>(key);
}

inline Real positive(SceneDocument& doc, std::string_view key) {
  const Real value = doc.get<Real>(key);
  return checked(doc, key, value, value > 0 && std::isfinite(value), "must be > 0 and finite");
}

inline Real non_negative(SceneDocument& doc, std::string_view key, std::optional<Real> fallback = {}) {
  const Real value = read(doc, key, fallback);
  return checked(doc, key, value, value >= 0 && std::isfinite(value), "must be >= 0 and finite");
}

// An integer lo <= value <= hi; required unless a fallback is given.
inline int integer_in(SceneDocument& doc, std::string_view key, int lo, int hi, std::optional<int> fallback = {}) {
  const std::int64_t value = read<std::int64_t>(doc, key, fallback);
  const std::string rule = hi == std::numeric_limits<int>::max()
                               ? "must be >= " + std::to_string(lo)
                               : "must be in " + std::to_string(lo) + ".." + std::to_string(hi);
  return static_cast<int>(checked(doc, key, value, lo <= value && value <= hi, rule));
}

inline int phase_index(SceneDocument& doc, std::string_view key, const SceneConfig& config,
                std::optional<int> fallback = {}) {
  return integer_in(doc, key, 0, static_cast<int>(config.phases.size()) - 1, fallback);
}

// An array with one entry per axis (unused components stay T{}).
template <class T>
std::array<T, 3> per_axis(SceneDocument& doc, std::string_view key, int dim,
                          std::optional<std::vector<T>> fallback = {}) {
  const std::vector<T> values = read(doc, key, fallback);
  if (static_cast<int>(values.size()) != dim)
    doc.fail(key, "expected " + std::to_string(dim) + " values (one per axis), got " + std::to_string(values.size()));
  std::array<T, 3> result{};
  std::copy(values.begin(), values.end(), result.begin());
  return result;
}

inline void check_ordered(const SceneDocument& doc, std::string_view max_key, const std::array<Real, 3>& min,
                   const std::array<Real, 3>& max, int dim) {
  for (int axis = 0; axis < dim; ++axis)
    if (!(max[axis] > min[axis]) || !std::isfinite(min[axis]) || !std::isfinite(max[axis]))
      doc.fail(max_key, "must be finite and exceed min on every axis (axis " + std::to_string(axis) + ": min " +
                            to_text(min[axis]) + ", max " + to_text(max[axis]) + ")");
}

// One of a fixed set of names, mapped to its enum value; `fallback` (a name) when absent.
template <class E>
E choice(SceneDocument& doc, std::string_view key, std::span<const std::pair<std::string_view, E>> names,
         std::string_view fallback) {
  const std::string value = doc.get_or<std::string>(key, std::string(fallback));
  std::string expected;
  for (const auto& [name, e] : names) {
    if (name == value) return e;
    expected += (expected.empty() ? "\"" : ", \"") + std::string(name) + "\"";
  }
  doc.fail(key, "expected one of " + expected + ", got \"" + value + "\"");
}

template <class E>
E choice(SceneDocument& doc, std::string_view key, std::initializer_list<std::pair<std::string_view, E>> names,
         std::string_view fallback) {
  return choice<E>(doc, key, std::span<const std::pair<std::string_view, E>>(names.begin(), names.size()), fallback);
}

}  // namespace sphst::scene_checks
