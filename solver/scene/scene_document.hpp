#pragma once
// A TOML scene file held in memory: typed access by dotted key, command-line overrides, and
// detection of keys that no reader asked for (unknown keys are errors, see
// docs/scene_reference.md).
//
// Keys are dotted paths from the root table: "discretization.dx". A component that is an
// integer indexes an array of tables: "phase.1.mu" is the key mu of the second [[phase]].
// Inline tables use the same paths: velocity = { speed = 0.05 } is "initial.velocity.speed".
#include <cstddef>
#include <filesystem>
#include <set>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <toml++/toml.h>

namespace sphst {

// A problem with one key of a scene file (or with the whole file when key() is empty).
// what() is "<file>: key '<key>': <reason>", or "<file>: <reason>" without a key.
class SceneError : public std::runtime_error {
 public:
  SceneError(std::filesystem::path file, std::string key, std::string reason);

  const std::filesystem::path& file() const { return file_; }
  const std::string& key() const { return key_; }
  const std::string& reason() const { return reason_; }

 private:
  std::filesystem::path file_;
  std::string key_;
  std::string reason_;
};

class SceneDocument {
 public:
  // Reads and parses a scene file; throws SceneError if it cannot be read or is not valid TOML.
  static SceneDocument load(const std::filesystem::path& file);
  // Parses scene text held in memory as if read from the file `name` (errors name it, and
  // relative paths such as [particles] file resolve against its folder); throws SceneError if
  // the text is not valid TOML.
  static SceneDocument parse(std::string_view text, std::filesystem::path name);

  // Applies one "--set key=value": value is in TOML syntax (0.1, "quintic", [0, 1], true).
  // Missing intermediate tables are created and the leaf may be new, so a misspelt key is
  // reported later as unknown. Throws SceneError for a malformed assignment.
  void apply_override(std::string_view assignment);

  // Typed access. Every accessor marks the key as consumed, present or not.
  // T is one of bool, std::int64_t, double (integers accepted), std::string, or a
  // std::vector of one of those (a TOML array). A wrong type throws
  // "expected <type>, got <type>".
  template <class T>
  T get(std::string_view key);  // required: throws "missing required key"
  template <class T>
  T get_or(std::string_view key, T fallback);
  template <class T>
  bool holds(std::string_view key);  // present and of type T
  bool has(std::string_view key);
  // Number of tables in an array of tables such as [[phase]] (0 if absent).
  std::size_t table_array_size(std::string_view key);

  // Throws SceneError(file(), key, reason).
  [[noreturn]] void fail(std::string_view key, std::string reason) const;

  // Throws "unknown key" for the first key (in file order) that no accessor consumed.
  void check_all_consumed() const;
  // Throws "unknown key" (with "did you mean") for the first key (in file order) that matches
  // none of `known`, in which '#' stands for any index of an array of tables ("phase.#.mu"); a
  // value where a table of known keys belongs passes (its reader names the wrong type).
  void check_keys_known(std::span<const std::string_view> known) const;

  // The scene as run (after overrides) as TOML text; parses back to the same table.
  std::string to_toml() const;
  // Identifies the scene as run: FNV-1a 64-bit of to_toml() as 16 hex digits. Not a
  // cryptographic hash. Comments and key order in the file do not change it.
  std::string content_hash() const;

  const std::filesystem::path& file() const { return file_; }
  std::filesystem::path folder() const { return file_.parent_path(); }

 private:
  SceneDocument(std::filesystem::path file, toml::table root);

  const toml::node* find(std::string_view key) const;
  const toml::node* consume(std::string_view key);
  bool is_consumed(const std::string& key) const;
  template <class T>
  T convert(const toml::node& node, std::string_view key) const;

  std::filesystem::path file_;
  toml::table root_;
  std::set<std::string, std::less<>> consumed_;  // every key an accessor was asked for
};

}  // namespace sphst
