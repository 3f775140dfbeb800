#include "telos/scenarios/yaml_node.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <unordered_map>
#include <utility>

#include <yaml-cpp/eventhandler.h>

#include "telos/core/input_file.hpp"
#include "telos/core/random_stream.hpp"

namespace telos::scenarios {

namespace {

std::string join(std::initializer_list<std::string_view> items) {
  std::string out;
  for (const auto item : items) {
    if (!out.empty()) out += ", ";
    out += item;
  }
  return out;
}

// Splits "a.b[2].c" into {"a", "b", "[2]", "c"}. Every key is non-empty and every index is
// decimal digits in brackets; anything else ("a..b", ".a", "a.", "a[1x]", "a[-1]", "a[", "a[0]b")
// throws naming the path.
std::vector<std::string> split_path(std::string_view path) {
  const auto bad = [&](const std::string& what) {
    throw InputError({"--set " + std::string(path)}, "not a key path: " + what);
  };
  std::vector<std::string> parts;
  std::size_t i = 0;
  while (i < path.size()) {
    if (path[i] == '[') {
      const std::size_t close = path.find(']', i);
      if (close == std::string_view::npos) bad("'[' without ']'");
      const std::string_view digits = path.substr(i + 1, close - i - 1);
      if (digits.empty() || digits.size() > 9 ||
          digits.find_first_not_of("0123456789") != std::string_view::npos) {
        bad("'[" + std::string(digits) + "]' is not a list index (expected [0], [1], ...)");
      }
      parts.emplace_back(path.substr(i, close - i + 1));
      i = close + 1;
      if (i < path.size() && path[i] != '.' && path[i] != '[') bad("expected '.' or '[' after ']'");
      if (i < path.size() && path[i] == '.') {
        ++i;
        if (i == path.size()) bad("it ends with '.'");
      }
      continue;
    }
    const std::size_t end = path.find_first_of(".[]", i);
    const std::string_view key = path.substr(i, end == std::string_view::npos ? end : end - i);
    if (key.empty())
      bad(i == 0 ? "it starts with '" + std::string(1, path[i]) + "'" : "an empty key");
    if (end != std::string_view::npos && path[end] == ']') bad("']' without '['");
    parts.emplace_back(key);
    i = end == std::string_view::npos ? path.size() : end;
    if (i < path.size() && path[i] == '.') {
      ++i;
      if (i == path.size()) bad("it ends with '.'");
    }
  }
  return parts;
}

void apply_override(YAML::Node& root, const Override& o) {
  const auto parts = split_path(o.path);
  if (parts.empty()) throw InputError({"--set"}, "an override needs a key path before '='");
  YAML::Node value;
  try {
    value = YAML::Load(o.value);
  } catch (const YAML::Exception& e) {
    throw InputError({"--set " + o.path}, "the value is not valid YAML: " + e.msg);
  }
  YAML::Node cur;
  cur.reset(root);
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const std::string& part = parts[i];
    const bool last = i + 1 == parts.size();
    if (part.front() == '[') {
      if (!cur.IsSequence()) {
        throw InputError({"--set " + o.path},
                         "'" + part + "' indexes something that is not a list");
      }
      const std::size_t index = std::stoul(part.substr(1, part.size() - 2));  // digits only
      if (index >= cur.size()) {
        throw InputError({"--set " + o.path}, "index " + std::to_string(index) +
                                                  " is past the end of a list of " +
                                                  std::to_string(cur.size()));
      }
      if (last) {
        cur[index] = value;
      } else {
        YAML::Node next = cur[index];
        cur.reset(next);
      }
    } else {
      if (cur.IsDefined() && !cur.IsMap() && !cur.IsNull()) {
        throw InputError({"--set " + o.path},
                         "'" + part + "' is a key of something that is not a map");
      }
      if (last) {
        cur[part] = value;
      } else {
        YAML::Node next = cur[part];
        cur.reset(next);
      }
    }
  }
}

// Throws at the second of two equal keys of one map, anywhere under `node` (yaml-cpp keeps the
// first silently). A node reached again through an alias has its anchor's mark and is walked
// once, so an alias bomb costs the size of its text, not of its expansion.
void check_duplicate_keys(const YAML::Node& node, const std::string& path, const std::string& file,
                          std::set<std::pair<int, int>>* walked) {
  if (!node.IsMap() && !node.IsSequence()) return;
  if (!walked->insert({node.Mark().line, node.Mark().column}).second) return;
  const auto child = [&](const std::string& key) { return path.empty() ? key : path + "." + key; };
  if (node.IsSequence()) {
    std::size_t i = 0;
    for (const auto& item : node) {
      check_duplicate_keys(item, path + "[" + std::to_string(i++) + "]", file, walked);
    }
    return;
  }
  std::map<std::string, YAML::Mark, std::less<>> first;
  for (const auto& kv : node) {
    if (!kv.first.IsScalar()) continue;  // the reader rejects a non-scalar key by its name
    const std::string& key = kv.first.Scalar();
    const auto [it, fresh] = first.emplace(key, kv.first.Mark());
    if (!fresh) {
      const YAML::Mark at = kv.first.Mark();
      throw InputError({file, at.line + 1, at.column + 1},
                       child(key) + ": duplicate key; it is first given at line " +
                           std::to_string(it->second.line + 1));
    }
    check_duplicate_keys(kv.second, child(key), file, walked);
  }
}

}  // namespace

Override parse_override(std::string_view text, std::string_view source) {
  const auto eq = text.find('=');
  if (eq == std::string_view::npos || eq == 0) {
    throw InputError({std::string(source)},
                     "expected key.path=value, got '" + std::string(text) + "'");
  }
  return {std::string(text.substr(0, eq)), std::string(text.substr(eq + 1))};
}

// Named, not anonymous: YamlNode::Reusable holds a MarkTable.
namespace marks {

// Where a node of a parsed file stands, and where its key does (a map's value).
struct NodeMarks {
  YAML::Mark node;
  YAML::Mark key = YAML::Mark::null_mark();
};
using MarkTable = std::unordered_map<std::string, NodeMarks>;

// Records the marks of `node` at `path` and of everything under it. Returns false when two
// nodes have one path ("a.b" as one key and as two), which the table cannot tell apart.
// @pre the tree has no alias (`has_alias`), so each node is met once.
bool record_marks(const YAML::Node& node, const std::string& path, YAML::Mark key,
                  MarkTable* table) {
  if (!table->emplace(path, NodeMarks{node.Mark(), key}).second) return false;
  if (node.IsSequence()) {
    std::size_t i = 0;
    for (const auto& item : node) {
      const std::string at = path + "[" + std::to_string(i++) + "]";
      if (!record_marks(item, at, YAML::Mark::null_mark(), table)) return false;
    }
  } else if (node.IsMap()) {
    for (const auto& kv : node) {
      const std::string k = kv.first.IsScalar() ? kv.first.Scalar() : std::string();
      if (!record_marks(kv.second, path.empty() ? k : path + "." + k, kv.first.Mark(), table)) {
        return false;
      }
    }
  }
  return true;
}

// Notes whether a document has an alias: an aliased node is one node in two places, which an
// override through one of them changes in both, and a copy of the tree would not keep so.
class AliasFinder : public YAML::EventHandler {
 public:
  bool found = false;
  void OnDocumentStart(const YAML::Mark&) override {}
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override { found = true; }
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t,
                const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}
};

// True when `text` (valid YAML) has an alias anywhere.
bool has_alias(const std::string& text) {
  std::istringstream in(text);
  YAML::Parser parser(in);
  AliasFinder finder;
  while (!finder.found && parser.HandleNextDocument(finder)) {
  }
  return finder.found;
}

}  // namespace marks

struct YamlNode::Reusable {
  std::string text;  // parsed again for each document when `copyable` is false
  YAML::Node root;   // read only, by any number of threads
  bool copyable = false;
  marks::MarkTable marks;  // by path ("" the root), as `child_path` and `at(i)` spell them
};

YamlNode::YamlNode(std::shared_ptr<const Document> doc, YAML::Node node, std::string path,
                   YAML::Mark mark)
    : doc_(std::move(doc)), node_(std::move(node)), path_(std::move(path)), mark_(mark) {}

YamlNode YamlNode::load_file(const std::filesystem::path& path,
                             const std::vector<Override>& overrides) {
  return load_string(read_input_file(path, kMaxConfigFileBytes), path.string(), overrides);
}

YamlNode YamlNode::load_string(const std::string& text, const std::string& source_name,
                               const std::vector<Override>& overrides) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw InputError({source_name, e.mark.line + 1, e.mark.column + 1}, "invalid YAML: " + e.msg);
  } catch (const YAML::Exception& e) {
    throw InputError({source_name}, "invalid YAML: " + e.msg);
  }
  if (!root || root.IsNull()) throw InputError({source_name}, "the file is empty");
  std::set<std::pair<int, int>> walked;
  check_duplicate_keys(root, "", source_name, &walked);
  auto doc = std::make_shared<Document>();
  doc->file = source_name;
  for (const auto& o : overrides) {
    apply_override(root, o);
    doc->overridden.push_back(o.path);
  }
  const YAML::Mark mark = root.Mark();
  return YamlNode(std::move(doc), root, "", mark);
}

YamlNode YamlNode::load_reusable(const std::filesystem::path& path) {
  auto reusable = std::make_shared<Reusable>();
  reusable->text = read_input_file(path, kMaxConfigFileBytes);
  const YamlNode parsed = load_string(reusable->text, path.string());
  reusable->root = parsed.node_;
  reusable->copyable =
      !marks::has_alias(reusable->text) &&
      marks::record_marks(reusable->root, "", YAML::Mark::null_mark(), &reusable->marks);
  if (!reusable->copyable) reusable->marks.clear();
  auto doc = std::make_shared<Document>();
  doc->file = path.string();
  doc->reused = std::move(reusable);
  return YamlNode(std::move(doc), parsed.node_, "", parsed.mark_);
}

YamlNode YamlNode::with_overrides(const std::vector<Override>& overrides) const {
  if (!doc_->reused || !path_.empty() || !doc_->overridden.empty()) {
    throw std::logic_error("YamlNode::with_overrides: not a root from load_reusable");
  }
  const Reusable& reused = *doc_->reused;
  if (!reused.copyable) return load_string(reused.text, doc_->file, overrides);
  // A deep copy, which the overrides then change exactly as a fresh parse would be changed; its
  // nodes carry no marks of their own, so `mark_at` reads the parse's by path.
  YAML::Node root = YAML::Clone(reused.root);
  auto doc = std::make_shared<Document>();
  doc->file = doc_->file;
  doc->reused = doc_->reused;
  for (const auto& o : overrides) {
    apply_override(root, o);
    doc->overridden.push_back(o.path);
  }
  return YamlNode(std::move(doc), root, "", mark_);
}

bool YamlNode::copies_parsed_tree() const { return doc_->reused && doc_->reused->copyable; }

YAML::Mark YamlNode::mark_at(const std::string& path, const YAML::Node& own, bool key) const {
  if (!doc_->reused || !doc_->reused->copyable) return own.Mark();
  const auto it = doc_->reused->marks.find(path);
  if (it == doc_->reused->marks.end()) return YAML::Mark::null_mark();  // an override made it
  return key ? it->second.key : it->second.node;
}

const std::string& YamlNode::file() const { return doc_->file; }

InputLocation YamlNode::location() const {
  for (const auto& o : doc_->overridden) {
    if (path_ == o || path_.starts_with(o + ".") || path_.starts_with(o + "[")) {
      return InputLocation("--set " + o);
    }
  }
  if (mark_.is_null()) {
    // A node no file line holds: made by a --set below it (`--set foo.bar=1` makes `foo`).
    for (const auto& o : doc_->overridden) {
      if (!path_.empty() && (o.starts_with(path_ + ".") || o.starts_with(path_ + "["))) {
        return InputLocation("--set " + o);
      }
    }
    return InputLocation(doc_->file);
  }
  return InputLocation(doc_->file, mark_.line + 1, mark_.column + 1);
}

std::string YamlNode::emit() const {
  YAML::Emitter out;
  out << node_;
  return out.c_str();
}

std::uint64_t YamlNode::content_hash() const { return hash_name(emit()); }

void YamlNode::fail(const std::string& what) const {
  InputLocation where = location();
  // A value set by `--set key.path` is located as "--set key.path": naming the path again would
  // print the key twice.
  if (path_.empty() || where.file != "--set " + path_) {
    throw InputError(std::move(where),
                     (path_.empty() ? std::string("(top level)") : path_) + ": " + what);
  }
  throw InputError(std::move(where), what);
}

std::string YamlNode::child_path(std::string_view key) const {
  return path_.empty() ? std::string(key) : path_ + "." + std::string(key);
}

std::string YamlNode::describe_scalar() const {
  if (is_null()) return "nothing";
  if (node_.IsMap()) return "a map";
  if (node_.IsSequence()) return "a list";
  return "'" + node_.Scalar() + "'";
}

bool YamlNode::has(std::string_view key) const {
  if (!node_.IsMap()) return false;
  for (const auto& kv : node_) {
    if (kv.first.Scalar() == key) return true;
  }
  return false;
}

std::optional<YamlNode> YamlNode::find(std::string_view key) const {
  if (!node_.IsMap())
    fail("expected a map with key '" + std::string(key) + "', got " + describe_scalar());
  for (const auto& kv : node_) {
    if (kv.first.Scalar() == key) {
      std::string path = child_path(key);
      const bool null = kv.second.IsNull();
      const YAML::Mark mark = mark_at(path, null ? kv.first : kv.second, null);
      return YamlNode(doc_, kv.second, std::move(path), mark);
    }
  }
  return std::nullopt;
}

YamlNode YamlNode::at(std::string_view key) const {
  auto child = find(key);
  if (!child) fail("missing required key '" + std::string(key) + "'");
  return *child;
}

std::size_t YamlNode::size() const {
  if (!node_.IsSequence()) fail("expected a list, got " + describe_scalar());
  return node_.size();
}

YamlNode YamlNode::at(std::size_t i) const {
  if (i >= size()) fail("expected at least " + std::to_string(i + 1) + " elements");
  const YAML::Node child = node_[i];
  std::string path = path_ + "[" + std::to_string(i) + "]";
  const YAML::Mark mark = mark_at(path, child, false);
  return YamlNode(doc_, child, std::move(path), mark);
}

std::vector<YamlNode> YamlNode::elements() const {
  std::vector<YamlNode> out;
  const std::size_t n = size();
  out.reserve(n);
  for (std::size_t i = 0; i < n; ++i) out.push_back(at(i));
  return out;
}

std::vector<std::string> YamlNode::keys() const {
  if (!node_.IsMap()) fail("expected a map, got " + describe_scalar());
  std::vector<std::string> out;
  for (const auto& kv : node_) out.push_back(kv.first.Scalar());
  return out;
}

void YamlNode::expect_keys(std::initializer_list<std::string_view> allowed) const {
  if (!node_.IsMap()) fail("expected a map, got " + describe_scalar());
  for (const auto& kv : node_) {
    const std::string key = kv.first.Scalar();
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
      const std::string path = child_path(key);
      YamlNode(doc_, kv.second, path, mark_at(path, kv.first, true))
          .fail("unknown key; expected one of: " + join(allowed));
    }
  }
}

void YamlNode::require_keys(std::initializer_list<std::string_view> required) const {
  for (const auto key : required) {
    if (!has(key)) fail("missing required key '" + std::string(key) + "'");
  }
}

double YamlNode::as_double() const {
  if (!node_.IsScalar()) fail("expected a number, got " + describe_scalar());
  double v = 0.0;
  try {
    v = node_.as<double>();
  } catch (const YAML::Exception&) {
    fail("expected a number, got " + describe_scalar());
  }
  if (!std::isfinite(v)) fail("expected a finite number, got " + describe_scalar());
  return v;
}

std::int64_t YamlNode::as_int() const {
  if (!node_.IsScalar()) fail("expected an integer, got " + describe_scalar());
  try {
    return node_.as<long long>();
  } catch (const YAML::Exception&) {
    fail("expected an integer, got " + describe_scalar());
  }
}

std::uint64_t YamlNode::as_uint() const {
  if (!node_.IsScalar() || node_.Scalar().starts_with('-')) {
    fail("expected a non-negative integer, got " + describe_scalar());
  }
  try {
    return node_.as<unsigned long long>();
  } catch (const YAML::Exception&) {
    fail("expected a non-negative integer, got " + describe_scalar());
  }
}

bool YamlNode::as_bool() const {
  if (node_.IsScalar()) {
    if (node_.Scalar() == "true") return true;
    if (node_.Scalar() == "false") return false;
  }
  fail("expected true or false, got " + describe_scalar());
}

std::string YamlNode::as_string() const {
  if (!node_.IsScalar()) fail("expected a string, got " + describe_scalar());
  return node_.Scalar();
}

std::vector<double> YamlNode::as_doubles(std::optional<std::size_t> n) const {
  if (!node_.IsSequence()) {
    fail(n ? "expected a list of " + std::to_string(*n) + " numbers, got " + describe_scalar()
           : "expected a list of numbers, got " + describe_scalar());
  }
  if (n && node_.size() != *n) {
    fail("expected a list of " + std::to_string(*n) + " numbers, got " +
         std::to_string(node_.size()));
  }
  std::vector<double> out;
  for (const auto& e : elements()) out.push_back(e.as_double());
  return out;
}

Vec3 YamlNode::as_vec3() const {
  const auto v = as_doubles(3);
  return {v[0], v[1], v[2]};
}

double YamlNode::as_double_in(double lo, double hi) const {
  const double v = as_double();
  if (v < lo || v > hi) {
    std::ostringstream os;
    os << "expected a number in [" << lo << ", " << hi << "], got " << node_.Scalar();
    fail(os.str());
  }
  return v;
}

double YamlNode::as_positive() const {
  const double v = as_double();
  if (!(v > 0.0)) fail("expected a positive number, got " + node_.Scalar());
  return v;
}

double YamlNode::as_non_negative() const {
  const double v = as_double();
  if (v < 0.0) fail("expected a number >= 0, got " + node_.Scalar());
  return v;
}

std::string YamlNode::as_choice(std::initializer_list<std::string_view> choices) const {
  const std::string v = as_string();
  if (std::find(choices.begin(), choices.end(), v) == choices.end()) {
    fail("expected one of: " + join(choices) + "; got '" + v + "'");
  }
  return v;
}

}  // namespace telos::scenarios
