#include "yaml_reader.hpp"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <set>
#include <sstream>

namespace soarsim::sim::yaml {
namespace {

/// An untagged plain scalar: not quoted ("!") and not tagged (!!str 0.1 is a
/// string, whatever it looks like).
bool is_plain(const YAML::Node& node) { return node.Tag() == "?"; }

/// A tag as written: tag:yaml.org,2002:str as !!str.
std::string short_tag(const std::string& tag) {
  const std::string core = "tag:yaml.org,2002:";
  return tag.rfind(core, 0) == 0 ? "!!" + tag.substr(core.size()) : tag;
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

bool is_yaml_non_finite(const std::string& text) {
  const std::string t = lower(text);
  return t == ".inf" || t == "+.inf" || t == "-.inf" || t == ".nan" || t == "inf" ||
         t == "-inf" || t == "nan";
}

std::string describe(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Null: return "nothing";
    case YAML::NodeType::Sequence: return "a list";
    case YAML::NodeType::Map: return "a mapping";
    case YAML::NodeType::Scalar:
      if (is_plain(node)) return "\"" + node.Scalar() + "\"";
      if (node.Tag() == "!") return "the string \"" + node.Scalar() + "\"";
      return "\"" + node.Scalar() + "\" tagged " + short_tag(node.Tag());
    case YAML::NodeType::Undefined: return "nothing";
  }
  return "something else";
}

template <class Int>
bool parse_integer(const std::string& text, Int& out) {
  const char* first = text.data();
  const char* last = text.data() + text.size();
  if (first != last && *first == '+') ++first;
  const auto [ptr, ec] = std::from_chars(first, last, out);
  return ec == std::errc() && ptr == last && first != last;
}

}  // namespace

std::string format_number(double v) {
  std::ostringstream s;
  s.precision(12);
  s << v;
  return s.str();
}

std::string violation(const Bounds& b, double v) {
  if (b.min && (b.min_inclusive ? v < *b.min : v <= *b.min)) {
    return std::string("must be ") + (b.min_inclusive ? ">= " : "> ") + format_number(*b.min);
  }
  if (b.max && (b.max_inclusive ? v > *b.max : v >= *b.max)) {
    return std::string("must be ") + (b.max_inclusive ? "<= " : "< ") + format_number(*b.max);
  }
  return {};
}

SourceMark mark_of(const YAML::Node& node) {
  const YAML::Mark m = node.Mark();
  if (m.is_null()) return {};
  return {m.line + 1, m.column + 1};
}

Document parse(std::string file, const std::string& text) {
  try {
    std::vector<YAML::Node> documents = YAML::LoadAll(text);
    if (documents.size() > 1) {
      throw ScenarioError(file, mark_of(documents[1]), "(yaml)",
                          "a second YAML document: a scenario file holds one");
    }
    return Document{file, documents.empty() ? YAML::Node() : documents.front()};
  } catch (const YAML::Exception& e) {
    const SourceMark where = e.mark.is_null() ? SourceMark{} : SourceMark{e.mark.line + 1, e.mark.column + 1};
    throw ScenarioError(file, where, "(yaml)", "syntax error: " + e.msg);
  }
}

Document load(const std::string& file, std::string* text_out) {
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    throw ScenarioError(file, SourceMark{}, "(file)",
                        std::string("cannot read the file: ") + std::strerror(errno));
  }
  // Read in chunks up to the limit: /dev/zero or a huge file is refused, not read on.
  std::string text;
  char chunk[65536];
  while (in.read(chunk, sizeof chunk) || in.gcount() > 0) {
    text.append(chunk, static_cast<std::size_t>(in.gcount()));
    if (text.size() > kMaxFileBytes) {
      throw ScenarioError(file, SourceMark{}, "(file)",
                          "larger than " + std::to_string(kMaxFileBytes >> 20) + " MiB: not a scenario file");
    }
  }
  Document doc = parse(file, text);
  if (text_out != nullptr) *text_out = std::move(text);
  return doc;
}

Map::Map(const Document& doc, const YAML::Node& node, std::string path, SourceMark where)
    : doc_(&doc), node_(node), path_(std::move(path)), mark_(where) {
  if (node.IsDefined() && !node.IsNull()) {
    mark_ = mark_of(node);
    if (!node.IsMap()) {
      throw ScenarioError(doc.file, mark_, path_.empty() ? "(document)" : path_,
                          "expected a mapping of keys, got " + describe(node));
    }
    for (auto it = node.begin(); it != node.end(); ++it) {
      entries_.emplace_back(it->first.Scalar(), it->second);
    }
  }
}

std::string Map::key_path(std::string_view key) const {
  return path_.empty() ? std::string(key) : path_ + "." + std::string(key);
}

const YAML::Node* Map::find(std::string_view key) const {
  for (const auto& [name, value] : entries_) {
    if (name == key) return &value;
  }
  return nullptr;
}

bool Map::has(std::string_view key) const { return find(key) != nullptr; }

// Registers key as known and records its mark; the value, or nullptr when absent.
const YAML::Node* Map::consume(std::string_view key) {
  known_.emplace_back(key);
  const YAML::Node* value = find(key);
  if (value != nullptr && doc_->marks != nullptr) (*doc_->marks)[key_path(key)] = mark(key);
  return value;
}

SourceMark Map::mark(std::string_view key) const {
  for (auto it = node_.begin(); node_.IsMap() && it != node_.end(); ++it) {
    if (it->first.Scalar() == key) return mark_of(it->first);
  }
  return mark_;
}

void Map::fail(std::string_view key, const std::string& message) const {
  throw ScenarioError(doc_->file, mark(key), key_path(key), message);
}

void Map::fail_here(const std::string& message) const {
  throw ScenarioError(doc_->file, mark_, path_.empty() ? "(document)" : path_, message);
}

std::string Map::scalar_text(std::string_view key, const YAML::Node& value,
                             std::string_view expected) const {
  if (!value.IsScalar()) {
    fail(key, "expected " + std::string(expected) + ", got " + describe(value));
  }
  return value.Scalar();
}

void Map::check(std::string_view key, double v, const Bounds& bounds) const {
  const std::string problem = violation(bounds, v);
  if (!problem.empty()) fail(key, problem + " (got " + format_number(v) + ")");
}

bool Map::read(std::string_view key, double& out, Bounds bounds) {
  const YAML::Node* value = consume(key);
  if (value == nullptr) return false;
  const std::string text = scalar_text(key, *value, "a number");
  if (!is_plain(*value)) fail(key, "expected a number, got " + describe(*value));
  if (is_yaml_non_finite(text)) fail(key, "must be a finite number (got " + text + ")");
  double v = 0.0;
  const char* first = text.data();
  const char* last = text.data() + text.size();
  if (first != last && *first == '+') ++first;
  const auto [ptr, ec] = std::from_chars(first, last, v);
  if (ec == std::errc::result_out_of_range) fail(key, "must be a finite number (got " + text + ")");
  if (ec != std::errc() || ptr != last || first == last) {
    fail(key, "expected a number, got " + describe(*value));
  }
  if (!std::isfinite(v)) fail(key, "must be a finite number (got " + text + ")");
  check(key, v, bounds);
  out = v;
  return true;
}

bool Map::read_range(std::string_view key, double& min, double& max, Bounds bounds) {
  const YAML::Node* value = consume(key);
  if (value == nullptr) return false;
  if (value->IsScalar()) {
    double v = 0.0;
    read(key, v, bounds);
    min = max = v;
    return true;
  }
  if (!value->IsSequence() || value->size() != 2) {
    fail(key, "expected a number or a list [min, max], got " + describe(*value));
  }
  double bound[2] = {0.0, 0.0};
  for (std::size_t i = 0; i < 2; ++i) {
    const YAML::Node item = (*value)[i];
    const std::string text = item.IsScalar() ? item.Scalar() : std::string();
    const char* first = text.data();
    const char* last = text.data() + text.size();
    if (first != last && *first == '+') ++first;
    const auto [ptr, ec] = std::from_chars(first, last, bound[i]);
    if (!item.IsScalar() || !is_plain(item) || ec != std::errc() || ptr != last || first == last) {
      fail(key, "expected a list [min, max] of numbers, got " + describe(item) + " in it");
    }
    if (!std::isfinite(bound[i]) || is_yaml_non_finite(text)) {
      fail(key, "must be finite numbers (got " + text + ")");
    }
    check(key, bound[i], bounds);
  }
  if (bound[0] > bound[1]) fail(key, "min is above max in [min, max]");
  min = bound[0];
  max = bound[1];
  return true;
}

bool Map::read(std::string_view key, int& out, Bounds bounds) {
  const YAML::Node* value = consume(key);
  if (value == nullptr) return false;
  const std::string text = scalar_text(key, *value, "an integer");
  int v = 0;
  if (!is_plain(*value) || !parse_integer(text, v)) {
    fail(key, "expected an integer, got " + describe(*value));
  }
  check(key, v, bounds);
  out = v;
  return true;
}

bool Map::read(std::string_view key, std::uint64_t& out) {
  const YAML::Node* value = consume(key);
  if (value == nullptr) return false;
  const std::string text = scalar_text(key, *value, "a non-negative integer");
  std::uint64_t v = 0;
  if (!is_plain(*value) || !parse_integer(text, v)) {
    fail(key, "expected a non-negative integer, got " + describe(*value));
  }
  out = v;
  return true;
}

bool Map::read(std::string_view key, bool& out) {
  const YAML::Node* value = consume(key);
  if (value == nullptr) return false;
  const std::string text = lower(scalar_text(key, *value, "true or false"));
  if (!is_plain(*value) || (text != "true" && text != "false")) {
    fail(key, "expected true or false, got " + describe(*value));
  }
  out = text == "true";
  return true;
}

bool Map::read(std::string_view key, std::string& out) {
  const YAML::Node* value = consume(key);
  if (value == nullptr) return false;
  out = scalar_text(key, *value, "a string");
  return true;
}

void Map::require(std::string_view key, double& out, Bounds bounds) {
  if (!read(key, out, bounds)) fail_here("missing required value " + key_path(key));
}

void Map::require(std::string_view key, int& out, Bounds bounds) {
  if (!read(key, out, bounds)) fail_here("missing required value " + key_path(key));
}

Map Map::map(std::string_view key) {
  const YAML::Node* value = consume(key);
  if (value == nullptr) return Map(*doc_, YAML::Node(), key_path(key), mark_);
  return Map(*doc_, *value, key_path(key), mark(key));
}

bool Map::sequence(std::string_view key,
                   const std::function<void(const YAML::Node&, const std::string&, SourceMark)>& each) {
  const YAML::Node* value = consume(key);
  if (value == nullptr) return false;
  if (!value->IsSequence()) fail(key, "expected a list, got " + describe(*value));
  for (std::size_t i = 0; i < value->size(); ++i) {
    const YAML::Node item = (*value)[i];
    each(item, key_path(key) + "[" + std::to_string(i) + "]", mark_of(item));
  }
  return true;
}

void Map::each_entry(const std::function<void(const std::string&, const YAML::Node&, SourceMark)>& each) {
  for (const auto& [name, value] : entries_) {
    known_.push_back(name);
    each(name, value, mark_of(value));
  }
}

void Map::finish() const {
  std::set<std::string> seen;
  for (auto it = node_.begin(); node_.IsMap() && it != node_.end(); ++it) {
    if (!it->first.IsScalar()) {
      throw ScenarioError(doc_->file, mark_of(it->first), path_.empty() ? "(document)" : path_,
                          "keys must be plain names");
    }
    const std::string name = it->first.Scalar();
    const std::string full = key_path(name);
    if (!seen.insert(name).second) {
      throw ScenarioError(doc_->file, mark_of(it->first), full, "duplicate key");
    }
    bool known = false;
    for (const auto& k : known_) known = known || k == name;
    if (!known) {
      std::string expected;
      std::set<std::string> unique(known_.begin(), known_.end());
      for (const auto& k : unique) expected += (expected.empty() ? "" : ", ") + k;
      throw ScenarioError(doc_->file, mark_of(it->first), full,
                          "unknown key (expected one of: " + expected + ")");
    }
  }
}

}  // namespace soarsim::sim::yaml
