#include "scene/scene_document.hpp"

#include "core/content_hash.hpp"

#include <algorithm>
#include <charconv>
#include <cstdint>
#include <fstream>
#include <iomanip>
#include <optional>
#include <sstream>
#include <system_error>
#include <tuple>
#include <vector>

namespace sphst {
namespace {

std::vector<std::string_view> split_key(std::string_view key) {
  std::vector<std::string_view> parts;
  for (std::size_t start = 0;;) {
    const std::size_t dot = key.find('.', start);
    parts.push_back(key.substr(start, dot - start));
    if (dot == std::string_view::npos) return parts;
    start = dot + 1;
  }
}

std::string join_key(const std::string& parent, std::string_view child) {
  return parent.empty() ? std::string(child) : parent + "." + std::string(child);
}

std::optional<std::size_t> parse_index(std::string_view text) {
  std::size_t index = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), index);
  if (error != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return index;
}

std::string_view trim(std::string_view text) {
  const std::size_t first = text.find_first_not_of(" \t");
  if (first == std::string_view::npos) return {};
  return text.substr(first, text.find_last_not_of(" \t") - first + 1);
}

std::string type_name(const toml::node& node) {
  switch (node.type()) {
    case toml::node_type::table: return "table";
    case toml::node_type::array: return "array";
    case toml::node_type::string: return "string";
    case toml::node_type::integer: return "integer";
    case toml::node_type::floating_point: return "float";
    case toml::node_type::boolean: return "boolean";
    case toml::node_type::date: return "date";
    case toml::node_type::time: return "time";
    case toml::node_type::date_time: return "date-time";
    default: return "nothing";
  }
}

bool is_table_array(const toml::node& node) {
  const toml::array* array = node.as_array();
  return array && std::all_of(array->begin(), array->end(), [](const toml::node& e) { return e.is_table(); });
}

// The scalar types an accessor can return: their name in messages and their conversion.
template <class T>
struct Scalar;
template <>
struct Scalar<bool> {
  static constexpr const char* name = "boolean";
  static std::optional<bool> from(const toml::node& node) { return node.value_exact<bool>(); }
};
template <>
struct Scalar<std::int64_t> {
  static constexpr const char* name = "integer";
  static std::optional<std::int64_t> from(const toml::node& node) { return node.value_exact<std::int64_t>(); }
};
template <>
struct Scalar<double> {
  static constexpr const char* name = "number";
  static std::optional<double> from(const toml::node& node) {
    if (auto integer = node.value_exact<std::int64_t>()) return static_cast<double>(*integer);
    return node.value_exact<double>();
  }
};
// A single-precision build (SPHST_REAL_FLOAT) reads its Real values as numbers rounded to float.
template <>
struct Scalar<float> {
  static constexpr const char* name = "number";
  static std::optional<float> from(const toml::node& node) {
    if (auto number = Scalar<double>::from(node)) return static_cast<float>(*number);
    return std::nullopt;
  }
};
template <>
struct Scalar<std::string> {
  static constexpr const char* name = "string";
  static std::optional<std::string> from(const toml::node& node) { return node.value_exact<std::string>(); }
};

template <class T>
struct IsVector : std::false_type {};
template <class T>
struct IsVector<std::vector<T>> : std::true_type {};

template <class T>
bool matches(const toml::node& node) {
  if constexpr (IsVector<T>::value) {
    const toml::array* array = node.as_array();
    return array && std::all_of(array->begin(), array->end(),
                                [](const toml::node& e) { return matches<typename T::value_type>(e); });
  } else {
    return Scalar<T>::from(node).has_value();
  }
}

// A key that is not a table or array of tables, with where it starts in the file (line 0:
// set by an override).
struct Leaf {
  std::string key;
  toml::source_position at;
};

void collect_leaves(const toml::node& node, const std::string& key, std::vector<Leaf>& leaves) {
  if (const toml::table* table = node.as_table(); table && !table->empty()) {
    for (const auto& [child_key, child] : *table) collect_leaves(child, join_key(key, child_key.str()), leaves);
  } else if (const toml::array* array = node.as_array(); array && !array->empty() && is_table_array(*array)) {
    for (std::size_t i = 0; i < array->size(); ++i) collect_leaves(*array->get(i), join_key(key, std::to_string(i)), leaves);
  } else {
    leaves.push_back({key, node.source().begin});
  }
}

// Levenshtein distance.
std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t substitution = diagonal + (a[i - 1] == b[j - 1] ? 0 : 1);
      diagonal = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, substitution});
    }
  }
  return row[b.size()];
}

std::string did_you_mean(const std::string& key, const std::set<std::string, std::less<>>& known) {
  constexpr std::size_t max_distance = 2;
  const std::string* best = nullptr;
  std::size_t best_distance = max_distance + 1;
  for (const std::string& candidate : known) {
    const std::size_t distance = edit_distance(key, candidate);
    if (distance < best_distance) best = &candidate, best_distance = distance;
  }
  return best ? " (did you mean '" + *best + "'?)" : "";
}

}  // namespace

SceneError::SceneError(std::filesystem::path file, std::string key, std::string reason)
    : std::runtime_error(file.string() + ": " + (key.empty() ? "" : "key '" + key + "': ") + reason),
      file_(std::move(file)),
      key_(std::move(key)),
      reason_(std::move(reason)) {}

SceneDocument::SceneDocument(std::filesystem::path file, toml::table root)
    : file_(std::move(file)), root_(std::move(root)) {}

SceneDocument SceneDocument::load(const std::filesystem::path& file) {
  std::error_code error;
  std::ifstream in(file, std::ios::binary);
  if (!std::filesystem::is_regular_file(file, error) || !in) throw SceneError(file, "", "cannot read the scene file");
  std::ostringstream text;
  text << in.rdbuf();
  return parse(text.str(), file);
}

SceneDocument SceneDocument::parse(std::string_view text, std::filesystem::path name) {
  try {
    toml::table root = toml::parse(text, name.string());
    return SceneDocument(std::move(name), std::move(root));
  } catch (const toml::parse_error& parse_error) {
    const toml::source_position& at = parse_error.source().begin;
    throw SceneError(name, "",
                     "TOML syntax error at line " + std::to_string(at.line) + ", column " +
                         std::to_string(at.column) + ": " + std::string(parse_error.description()));
  }
}

void SceneDocument::apply_override(std::string_view assignment) {
  const std::size_t equals = assignment.find('=');
  const std::string key(trim(assignment.substr(0, equals)));
  const std::string value(equals == std::string_view::npos ? "" : trim(assignment.substr(equals + 1)));
  const std::string malformed = "malformed override '" + std::string(assignment) + "': ";
  if (equals == std::string_view::npos) fail(key, malformed + "expected key=value");
  const std::vector<std::string_view> parts = split_key(key);
  if (std::any_of(parts.begin(), parts.end(), [](std::string_view p) { return p.empty(); }))
    fail(key, malformed + "empty key or key component");

  toml::table parsed;
  try {
    parsed = toml::parse("v = " + value);
  } catch (const toml::parse_error& parse_error) {
    fail(key, malformed + "invalid TOML value: " + std::string(parse_error.description()));
  }
  if (parsed.size() != 1) fail(key, malformed + "invalid TOML value");
  const toml::node& new_value = *parsed.get("v");

  // Walk to the parent of the leaf, creating missing tables; then set the leaf.
  toml::node* node = &root_;
  std::string path;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const bool leaf = i + 1 == parts.size();
    if (toml::table* table = node->as_table()) {
      if (leaf) table->insert_or_assign(parts[i], new_value);
      else node = &table->emplace<toml::table>(parts[i]).first->second;
    } else if (toml::array* array = node->as_array()) {
      const std::optional<std::size_t> index = parse_index(parts[i]);
      if (!index || *index >= array->size())
        fail(key, malformed + "'" + path + "' has " + std::to_string(array->size()) + " elements, no index '" +
                      std::string(parts[i]) + "'");
      if (leaf) array->replace(array->cbegin() + static_cast<std::ptrdiff_t>(*index), new_value);
      else node = array->get(*index);
    } else {
      fail(key, malformed + "'" + path + "' is not a table (got " + type_name(*node) + ")");
    }
    path = join_key(path, parts[i]);
  }
}

const toml::node* SceneDocument::find(std::string_view key) const {
  const toml::node* node = &root_;
  std::string path;
  for (std::string_view part : split_key(key)) {
    if (const toml::table* table = node->as_table()) {
      node = table->get(part);
    } else if (const toml::array* array = node->as_array()) {
      const std::optional<std::size_t> index = parse_index(part);
      node = index ? array->get(*index) : nullptr;
    } else {
      fail(path, "expected table, got " + type_name(*node));
    }
    if (!node) return nullptr;
    path = join_key(path, part);
  }
  return node;
}

const toml::node* SceneDocument::consume(std::string_view key) {
  consumed_.emplace(key);
  return find(key);
}

bool SceneDocument::is_consumed(const std::string& key) const {
  // A table counts as consumed if any key inside it was asked for.
  if (consumed_.contains(key)) return true;
  const std::string prefix = key + ".";
  const auto next = consumed_.lower_bound(prefix);
  return next != consumed_.end() && next->starts_with(prefix);
}

template <class T>
T SceneDocument::convert(const toml::node& node, std::string_view key) const {
  if constexpr (IsVector<T>::value) {
    const toml::array* array = node.as_array();
    if (!array) fail(key, "expected array, got " + type_name(node));
    T values;
    for (std::size_t i = 0; i < array->size(); ++i)
      values.push_back(convert<typename T::value_type>(*array->get(i), join_key(std::string(key), std::to_string(i))));
    return values;
  } else {
    if (std::optional<T> value = Scalar<T>::from(node)) return *value;
    fail(key, std::string("expected ") + Scalar<T>::name + ", got " + type_name(node));
  }
}

template <class T>
T SceneDocument::get(std::string_view key) {
  const toml::node* node = consume(key);
  if (!node) fail(key, "missing required key");
  return convert<T>(*node, key);
}

template <class T>
T SceneDocument::get_or(std::string_view key, T fallback) {
  const toml::node* node = consume(key);
  return node ? convert<T>(*node, key) : fallback;
}

template <class T>
bool SceneDocument::holds(std::string_view key) {
  const toml::node* node = consume(key);
  return node && matches<T>(*node);
}

bool SceneDocument::has(std::string_view key) { return consume(key) != nullptr; }

std::size_t SceneDocument::table_array_size(std::string_view key) {
  const toml::node* node = consume(key);
  if (!node) return 0;
  if (!is_table_array(*node)) fail(key, "expected array of tables, got " + type_name(*node));
  return node->as_array()->size();
}

void SceneDocument::fail(std::string_view key, std::string reason) const {
  throw SceneError(file_, std::string(key), std::move(reason));
}

namespace {

// The first of the leaves in file order, keys set by overrides (line 0) last; nullptr if none.
const Leaf* first_in_file_order(const std::vector<Leaf>& leaves) {
  const auto file_order = [](const Leaf& leaf) { return std::tuple(leaf.at.line == 0, leaf.at.line, leaf.at.column); };
  const auto first = std::min_element(leaves.begin(), leaves.end(),
                                      [&](const Leaf& a, const Leaf& b) { return file_order(a) < file_order(b); });
  return first == leaves.end() ? nullptr : &*first;
}

// The dot-separated parts of a key, and whether a part is an index into an array of tables.
std::vector<std::string_view> key_parts(std::string_view key) {
  std::vector<std::string_view> parts;
  for (std::size_t start = 0; start <= key.size();) {
    const std::size_t end = std::min(key.find('.', start), key.size());
    parts.push_back(key.substr(start, end - start));
    start = end + 1;
  }
  return parts;
}
bool is_index(std::string_view part) {
  return !part.empty() && std::all_of(part.begin(), part.end(), [](char c) { return c >= '0' && c <= '9'; });
}

// A key with each index part replaced by '#' ("phase.1.mu" -> "phase.#.mu").
std::string key_pattern(std::string_view key) {
  std::string pattern;
  for (std::string_view part : key_parts(key)) pattern.append(pattern.empty() ? "" : ".").append(is_index(part) ? "#" : part);
  return pattern;
}

// A pattern with its '#' parts replaced by the index parts of key, in order (the suggestion shown for key).
std::string with_indices_of(std::string_view pattern, std::string_view key) {
  std::vector<std::string_view> indices = key_parts(key);
  std::erase_if(indices, [](std::string_view part) { return !is_index(part); });
  std::string text;
  std::size_t next = 0;
  for (std::string_view part : key_parts(pattern)) {
    const bool substituted = part == "#" && next < indices.size();
    text.append(text.empty() ? "" : ".").append(substituted ? indices[next++] : part);
  }
  return text;
}

}  // namespace

void SceneDocument::check_all_consumed() const {
  std::vector<Leaf> unknown;
  if (!root_.empty()) collect_leaves(root_, "", unknown);
  std::erase_if(unknown, [this](const Leaf& leaf) { return is_consumed(leaf.key); });
  if (const Leaf* first = first_in_file_order(unknown)) fail(first->key, "unknown key" + did_you_mean(first->key, consumed_));
}

void SceneDocument::check_keys_known(std::span<const std::string_view> known) const {
  std::vector<Leaf> unknown;
  if (!root_.empty()) collect_leaves(root_, "", unknown);
  std::erase_if(unknown, [&](const Leaf& leaf) {  // a known key, or the table of known keys (its reader names a wrong type)
    const std::string pattern = key_pattern(leaf.key);
    return std::any_of(known.begin(), known.end(), [&](std::string_view k) {
      return k == pattern || (k.size() > pattern.size() && k.starts_with(pattern) && k[pattern.size()] == '.');
    });
  });
  const Leaf* first = first_in_file_order(unknown);
  if (!first) return;
  std::set<std::string, std::less<>> candidates;
  for (std::string_view pattern : known) candidates.insert(with_indices_of(pattern, first->key));
  fail(first->key, "unknown key" + did_you_mean(first->key, candidates));
}

std::string SceneDocument::to_toml() const {
  std::ostringstream out;
  out << toml::toml_formatter(root_) << '\n';
  return out.str();
}

std::string SceneDocument::content_hash() const { return sphst::content_hash(to_toml()); }

#define SPHST_SCENE_ACCESSORS(T)                                    \
  template T SceneDocument::get<T>(std::string_view);               \
  template T SceneDocument::get_or<T>(std::string_view, T);         \
  template bool SceneDocument::holds<T>(std::string_view);
SPHST_SCENE_ACCESSORS(bool)
SPHST_SCENE_ACCESSORS(std::int64_t)
SPHST_SCENE_ACCESSORS(double)
SPHST_SCENE_ACCESSORS(float)
SPHST_SCENE_ACCESSORS(std::string)
SPHST_SCENE_ACCESSORS(std::vector<bool>)
SPHST_SCENE_ACCESSORS(std::vector<std::int64_t>)
SPHST_SCENE_ACCESSORS(std::vector<double>)
SPHST_SCENE_ACCESSORS(std::vector<float>)
SPHST_SCENE_ACCESSORS(std::vector<std::string>)
#undef SPHST_SCENE_ACCESSORS

}  // namespace sphst
