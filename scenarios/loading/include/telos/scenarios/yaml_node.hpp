#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <filesystem>
#include <initializer_list>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "telos/core/eigen.hpp"
#include "telos/core/input_error.hpp"

namespace telos::scenarios {

/// One `--set key.path=value` override from the command line. `value` is read as YAML, so
/// `--set robot.start=[0,3.14,3.14,0,0,0]` sets a sequence.
struct Override {
  std::string path;   ///< dotted key path, e.g. "inference.delta"
  std::string value;  ///< YAML text
};

/// Parses "key.path=value". Throws `telos::InputError` naming `source` when there is no '='
/// or the path is empty.
[[nodiscard]] Override parse_override(std::string_view text, std::string_view source = "--set");

/// A strict, location-aware view of one node of a YAML document. Every failure throws
/// `telos::InputError` whose message reads `file:line:column: key.path: what was expected`
/// (for a value set by `--set`, the location is `--set key.path`).
class YamlNode {
 public:
  /// Parses `path`. Throws `telos::InputError` when it cannot be read or is not valid YAML
  /// (with the parser's line and column), then applies `overrides` in order.
  [[nodiscard]] static YamlNode load_file(const std::filesystem::path& path,
                                          const std::vector<Override>& overrides = {});
  /// As `load_file`, for text that claims to come from `source_name`.
  [[nodiscard]] static YamlNode load_string(const std::string& text, const std::string& source_name,
                                            const std::vector<Override>& overrides = {});
  /// As `load_file` without overrides, kept so that `with_overrides` can make documents with
  /// overrides from it without reading or parsing the file again. Throws what `load_file` throws.
  [[nodiscard]] static YamlNode load_reusable(const std::filesystem::path& path);
  /// The document `load_file(file(), overrides)` gives, made from this one: the same content, the
  /// same content hash and the same location in every message, without reading or parsing the
  /// file. Several threads may make documents from one reusable document at once. Throws what
  /// `load_file` throws for a bad override. @pre this is a root from `load_reusable` (else throws
  /// `std::logic_error`).
  [[nodiscard]] YamlNode with_overrides(const std::vector<Override>& overrides) const;
  /// True when `with_overrides` copies this document's parsed tree; false when it parses the
  /// file's text again (a file with an alias, or not a root from `load_reusable`).
  [[nodiscard]] bool copies_parsed_tree() const;

  [[nodiscard]] bool is_map() const { return node_.IsMap(); }
  [[nodiscard]] bool is_sequence() const { return node_.IsSequence(); }
  [[nodiscard]] bool is_scalar() const { return node_.IsScalar(); }
  [[nodiscard]] bool is_null() const { return !node_ || node_.IsNull(); }

  /// The dotted path of this node from the document root ("" for the root).
  [[nodiscard]] const std::string& path() const { return path_; }
  /// The file this node was read from.
  [[nodiscard]] const std::string& file() const;
  /// Where this node stands: file, 1-based line and column (or the `--set` that gave it).
  [[nodiscard]] InputLocation location() const;

  /// True when this map has `key` (a map only).
  [[nodiscard]] bool has(std::string_view key) const;
  /// The required child `key` of this map; throws when this is not a map or the key is missing.
  [[nodiscard]] YamlNode at(std::string_view key) const;
  /// The child `key` of this map, or nothing when it is absent (throws when this is not a map).
  [[nodiscard]] std::optional<YamlNode> find(std::string_view key) const;
  /// The number of elements of a sequence (throws when this is not a sequence).
  [[nodiscard]] std::size_t size() const;
  /// Element `i` of a sequence.
  [[nodiscard]] YamlNode at(std::size_t i) const;
  /// Every element of a sequence, in order.
  [[nodiscard]] std::vector<YamlNode> elements() const;
  /// The keys of a map in document order.
  [[nodiscard]] std::vector<std::string> keys() const;

  /// Throws for the first key of this map that is not in `allowed`, listing the allowed keys.
  void expect_keys(std::initializer_list<std::string_view> allowed) const;
  /// Throws when this map lacks any of `required`.
  void require_keys(std::initializer_list<std::string_view> required) const;

  [[nodiscard]] double as_double() const;  ///< a finite number
  [[nodiscard]] std::int64_t as_int() const;
  [[nodiscard]] std::uint64_t as_uint() const;
  [[nodiscard]] bool as_bool() const;  ///< true/false only
  [[nodiscard]] std::string as_string() const;
  /// A sequence of exactly `n` finite numbers (any n when `n` is nothing).
  [[nodiscard]] std::vector<double> as_doubles(std::optional<std::size_t> n = std::nullopt) const;
  [[nodiscard]] Vec3 as_vec3() const;

  /// A finite number in [lo, hi]; `what` is added to the message, e.g. "a probability".
  [[nodiscard]] double as_double_in(double lo, double hi) const;
  /// A finite number > 0.
  [[nodiscard]] double as_positive() const;
  /// A finite number >= 0.
  [[nodiscard]] double as_non_negative() const;
  /// One of `choices`.
  [[nodiscard]] std::string as_choice(std::initializer_list<std::string_view> choices) const;

  /// A 64-bit hash of this node's content as yaml-cpp emits it (comments and layout aside):
  /// the same document with the same overrides hashes the same on every machine.
  [[nodiscard]] std::uint64_t content_hash() const;
  /// The node's content emitted as YAML text.
  [[nodiscard]] std::string emit() const;

  /// Throws `telos::InputError` at this node: "<location>: <path>: <what>".
  [[noreturn]] void fail(const std::string& what) const;

 private:
  struct Reusable;  // a parsed file kept for `with_overrides`: its tree, its text, its marks
  struct Document {
    std::string file;
    std::vector<std::string> overridden;     // paths set by --set
    std::shared_ptr<const Reusable> reused;  // set for documents of `load_reusable`
  };
  YamlNode(std::shared_ptr<const Document> doc, YAML::Node node, std::string path, YAML::Mark mark);
  [[nodiscard]] std::string child_path(std::string_view key) const;
  [[nodiscard]] std::string describe_scalar() const;
  // Where the node (or, with `key`, the key) at `path` stands: `own`'s mark, or in a document of
  // `load_reusable` the mark of the same node in the file as parsed (none for one an override
  // made).
  [[nodiscard]] YAML::Mark mark_at(const std::string& path, const YAML::Node& own, bool key) const;

  std::shared_ptr<const Document> doc_;
  YAML::Node node_;
  std::string path_;
  YAML::Mark mark_;  // the node's own mark, or its key's when the node is absent
};

}  // namespace telos::scenarios
