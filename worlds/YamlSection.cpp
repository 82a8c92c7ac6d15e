#include "worlds/YamlSection.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "worlds/InputText.hpp"
#include "worlds/ScenarioSchema.hpp"

namespace slungsim {
namespace {

std::string mark(const std::string& file, const YAML::Mark& m) {
  return positionText(file, m.line, m.column);
}

/// A YAML scalar as a finite double, or +inf for the YAML infinity spellings; nullopt otherwise.
std::optional<double> parseNumber(const std::string& s) {
  if (s == ".inf" || s == ".Inf" || s == ".INF" || s == "+.inf" || s == "inf") return INFINITY;
  if (s == "-.inf" || s == "-.Inf" || s == "-.INF" || s == "-inf") return -INFINITY;
  std::istringstream in(s);
  double value = 0;
  in >> value;
  if (in.fail() || !in.eof() || !std::isfinite(value)) return std::nullopt;
  return value;
}

/// Decimal digits with an optional sign, as an integer type T; nullopt if not an integer or out
/// of T's range (`out_of_range` tells which).
template <typename T>
std::optional<T> parseWhole(const std::string& s, bool& out_of_range) {
  out_of_range = false;
  std::string digits = s;
  if (!digits.empty() && digits[0] == '+') digits.erase(0, 1);
  const bool negative = !digits.empty() && digits[0] == '-';
  const std::size_t first_digit = negative ? 1 : 0;
  if (digits.size() <= first_digit || !std::all_of(digits.begin() + first_digit, digits.end(),
                                                   [](char c) { return c >= '0' && c <= '9'; })) {
    return std::nullopt;
  }
  T value{};
  const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  if (ec == std::errc::result_out_of_range || (negative && std::is_unsigned_v<T>)) {
    out_of_range = true;
    return std::nullopt;
  }
  if (ec != std::errc() || end != digits.data() + digits.size()) return std::nullopt;
  return value;
}

thread_local NumberKeyRecorder* active_recorder = nullptr;

/// "; did you mean 'x'?" for the known key `key` most likely stands for (ScenarioSchema.hpp).
std::string suggestion(const std::string& key, const std::vector<std::string>& known) {
  const std::string match = suggestKey(key, known);
  return match.empty() ? "" : "; did you mean '" + match + "'?";
}

}  // namespace

NumberKeyRecorder::NumberKeyRecorder() : previous_(active_recorder) {
  active_recorder = this;
}

NumberKeyRecorder::~NumberKeyRecorder() {
  active_recorder = previous_;
}

void NumberKeyRecorder::record(const std::string& path, Kind kind) {
  if (active_recorder != nullptr) active_recorder->keys_.push_back({path, kind});
}

std::pair<std::string, std::string> distinctNumberTexts(double a, double b) {
  // 17 significant digits tell any two doubles apart; stop at the first precision that does.
  for (int digits = 6; digits < 17; ++digits) {
    std::string ta = numberText(a, digits), tb = numberText(b, digits);
    if (ta != tb || a == b) return {ta, tb};
  }
  return {numberText(a, 17), numberText(b, 17)};
}

YamlSection::YamlSection(YAML::Node node, std::string path, std::shared_ptr<const YamlDocument> doc)
    : node_(std::move(node)), path_(std::move(path)), doc_(std::move(doc)) {
  if (node_ && node_.IsDefined() && node_.IsNull() && !path_.empty()) {
    fail("", "expected a mapping of keys, got null (remove the key to use the defaults)");
  }
  if (node_ && node_.IsDefined() && !node_.IsNull() && !node_.IsMap()) {
    fail("", "expected a mapping of keys, got " + describe(node_));
  }
  rejectDuplicateKeys();
}

void YamlSection::rejectDuplicateKeys() const {
  if (!node_ || !node_.IsMap()) return;
  std::map<std::string, YAML::Mark> seen;
  for (const auto& kv : node_) {
    if (!kv.first.IsScalar()) {
      throw ScenarioError(location(kv.first, path_), path_,
                          "expected plain keys, got a key that is " + describe(kv.first));
    }
    const std::string key = kv.first.Scalar();
    const auto [it, inserted] = seen.emplace(key, kv.first.Mark());
    if (!inserted) {
      throw ScenarioError(location(kv.first, keyPath(key)), keyPath(printable(key)),
                          "duplicate key (first given at " + mark(doc_->file, it->second) +
                              "); give each key once");
    }
  }
}

std::string YamlSection::keyPath(const std::string& key) const {
  if (key.empty()) return path_;
  return path_.empty() ? key : path_ + "." + key;
}

std::string YamlSection::location(const YAML::Node& node, const std::string& key_path) const {
  auto it = doc_->overrides.find(key_path);
  if (it != doc_->overrides.end()) return it->second;
  for (const auto& [path, text] : doc_->overrides) {
    if (key_path.rfind(path + ".", 0) == 0) return text;  // inside an overridden mapping
  }
  if (node && node.Mark().line >= 0) return mark(doc_->file, node.Mark());
  for (const auto& [path, text] : doc_->overrides) {
    if (path.rfind(key_path + ".", 0) == 0) return text;  // a mapping an override created
  }
  if (node_ && node_.Mark().line >= 0) return mark(doc_->file, node_.Mark());
  return doc_->file;
}

void YamlSection::fail(const std::string& key, const std::string& message) const {
  YAML::Node at = key.empty() ? node_ : child(key);
  if (!key.empty() && at.IsDefined() && at.IsNull()) at = keyNode(key);  // `key:` with no value
  throw ScenarioError(location(at, keyPath(key)), keyPath(key), message);
}

YAML::Node YamlSection::keyNode(const std::string& key) const {
  if (node_ && node_.IsMap()) {
    for (const auto& kv : node_) {
      if (kv.first.IsScalar() && kv.first.Scalar() == key) return kv.first;
    }
  }
  return YAML::Node(YAML::NodeType::Undefined);
}

std::string YamlSection::describe(const YAML::Node& node) {
  if (!node || !node.IsDefined()) return "nothing";
  if (node.IsNull()) return "null";
  if (node.IsScalar()) return "\"" + printable(node.Scalar()) + "\"";
  if (node.IsSequence()) return "a list";
  return "a mapping";
}

std::string YamlSection::written(const std::string& key) const {
  const YAML::Node n = child(key);
  return n && n.IsScalar() ? printable(n.Scalar()) : std::string();
}

YAML::Node YamlSection::child(const std::string& key) const {
  const YAML::Node absent(YAML::NodeType::Undefined);
  if (!node_ || !node_.IsMap()) return absent;
  for (const auto& kv : node_) {
    if (kv.first.IsScalar() && kv.first.Scalar() == key) return kv.second;
  }
  return absent;
}

bool YamlSection::has(const std::string& key) const {
  const YAML::Node n = child(key);
  return n && n.IsDefined() && !n.IsNull();
}

YAML::Node YamlSection::value(const std::string& key, const std::string& expected) {
  used_.insert(key);
  const YAML::Node n = child(key);
  if (n && n.IsDefined() && n.IsNull()) {
    fail(key, "expected " + expected + ", got null (remove the key to use the default)");
  }
  return n;
}

double YamlSection::number(const std::string& key, double fallback, const NumberRule& rule) {
  NumberKeyRecorder::record(keyPath(key), NumberKeyRecorder::Kind::Number);
  const YAML::Node n = value(key, rule.expectation());
  if (!n) return fallback;
  const std::optional<double> v = n.IsScalar() ? parseNumber(n.Scalar()) : std::nullopt;
  if (!v || !rule.accepts(*v)) {
    fail(key, "expected " + rule.expectation() + ", got " + describe(n));
  }
  return *v;
}

int YamlSection::integer(const std::string& key, int fallback, int min_value, int max_value) {
  const std::string expected =
      "a whole number in [" + std::to_string(min_value) + ", " + std::to_string(max_value) + "]";
  NumberKeyRecorder::record(keyPath(key), NumberKeyRecorder::Kind::Integer);
  const YAML::Node n = value(key, expected);
  if (!n) return fallback;
  bool out_of_range = false;
  const std::optional<long long> v =
      n.IsScalar() ? parseWhole<long long>(n.Scalar(), out_of_range) : std::nullopt;
  if (!v || *v < min_value || *v > max_value) {
    fail(key, "expected " + expected + ", got " + describe(n));
  }
  return static_cast<int>(*v);
}

std::uint64_t YamlSection::unsignedInteger(const std::string& key, std::uint64_t fallback) {
  const std::string expected = "a whole number in [0, 18446744073709551615]";
  NumberKeyRecorder::record(keyPath(key), NumberKeyRecorder::Kind::Integer);
  const YAML::Node n = value(key, expected);
  if (!n) return fallback;
  bool out_of_range = false;
  const std::optional<std::uint64_t> v =
      n.IsScalar() ? parseWhole<std::uint64_t>(n.Scalar(), out_of_range) : std::nullopt;
  if (!v) fail(key, "expected " + expected + ", got " + describe(n));
  return *v;
}

bool YamlSection::boolean(const std::string& key, bool fallback) {
  const YAML::Node n = value(key, "true or false");
  if (!n) return fallback;
  bool v = false;
  if (!n.IsScalar() || !YAML::convert<bool>::decode(n, v)) {
    fail(key, "expected true or false, got " + describe(n));
  }
  return v;
}

std::string YamlSection::text(const std::string& key, const std::string& fallback,
                              const std::vector<std::string>& allowed) {
  const YAML::Node n = value(key, "a string");
  if (!n) return fallback;
  if (!n.IsScalar()) fail(key, "expected a string, got " + describe(n));
  const std::string v = n.Scalar();
  if (!isValidUtf8(v)) fail(key, "expected valid UTF-8 text, got " + describe(n));
  if (!allowed.empty() && std::find(allowed.begin(), allowed.end(), v) == allowed.end()) {
    fail(key,
         "expected one of " + joinNames(allowed) + ", got \"" + v + "\"" + didYouMean(v, allowed));
  }
  return v;
}

Eigen::Vector3d YamlSection::vector3(const std::string& key, const Eigen::Vector3d& fallback,
                                     const NumberRule& rule) {
  const std::string expected = "a list of 3 numbers [x, y, z], each " + rule.expectation();
  NumberKeyRecorder::record(keyPath(key), NumberKeyRecorder::Kind::Vector);
  const YAML::Node n = value(key, expected);
  if (!n) return fallback;
  Eigen::Vector3d v;
  bool ok = n.IsSequence() && n.size() == 3;
  for (int i = 0; ok && i < 3; ++i) {
    const std::optional<double> c = n[i].IsScalar() ? parseNumber(n[i].Scalar()) : std::nullopt;
    ok = c && rule.accepts(*c);
    if (ok) v[i] = *c;
  }
  if (!ok) {
    std::string got = describe(n);
    if (n.IsSequence() && n.size() == 3) {
      got = "[" + describe(n[0]) + ", " + describe(n[1]) + ", " + describe(n[2]) + "]";
    }
    fail(key, "expected " + expected + ", got " + got);
  }
  return v;
}

YamlSection YamlSection::section(const std::string& key) {
  return YamlSection(value(key, "a mapping of keys"), keyPath(key), doc_);
}

std::vector<YamlSection> YamlSection::sections(const std::string& key) {
  const YAML::Node n = value(key, "a list of mappings");
  std::vector<YamlSection> out;
  if (!n) return out;
  if (!n.IsSequence()) fail(key, "expected a list of mappings, got " + describe(n));
  for (std::size_t i = 0; i < n.size(); ++i) {
    const YAML::Node element = n[i];
    const std::string path = keyPath(key) + "." + std::to_string(i);
    if (!element.IsMap()) {
      throw ScenarioError(location(element.IsNull() ? n : element, path), path,
                          "expected a mapping of keys, got " + describe(element));
    }
    out.emplace_back(element, path, doc_);
  }
  return out;
}

std::vector<std::string> YamlSection::keys() const {
  std::vector<std::string> out;
  if (!node_ || !node_.IsMap()) return out;
  for (const auto& kv : node_) out.push_back(kv.first.Scalar());
  return out;
}

bool YamlSection::overridden(const std::string& key) const {
  const std::string path = keyPath(key);
  for (const auto& [override_path, text] : doc_->overrides) {
    if (path == override_path || path.rfind(override_path + ".", 0) == 0) return true;
  }
  return false;
}

void YamlSection::addKnownKeys(const std::vector<std::string>& names) {
  known_.insert(known_.end(), names.begin(), names.end());
}

void YamlSection::finish() const {
  if (!node_ || !node_.IsMap()) return;
  std::vector<std::string> known(used_.begin(), used_.end());
  known.insert(known.end(), known_.begin(), known_.end());
  for (const auto& kv : node_) {
    const std::string key = kv.first.Scalar();
    if (!used_.contains(key)) {
      throw ScenarioError(
          location(kv.first, keyPath(key)), keyPath(printable(key)),
          "unknown key (see worlds/README.md for the schema)" + suggestion(key, known));
    }
  }
}

}  // namespace slungsim
