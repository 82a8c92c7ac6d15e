#include "worlds/YamlSection.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace slungsim {

NumberRule NumberRule::between(double lo, double hi) {
  std::ostringstream words;
  words << "a number in [" << lo << ", " << hi << "]";
  return {[lo, hi](double v) { return v >= lo && v <= hi; }, words.str()};
}

YamlSection::YamlSection(YAML::Node node, std::string path, std::shared_ptr<const YamlDocument> doc)
    : node_(std::move(node)), path_(std::move(path)), doc_(std::move(doc)) {
  if (node_ && node_.IsDefined() && !node_.IsNull() && !node_.IsMap()) {
    fail("", "expected a mapping of keys, got " + describe(node_));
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
  if (node && node.Mark().line >= 0) {
    return doc_->file + ":" + std::to_string(node.Mark().line + 1) + ":" +
           std::to_string(node.Mark().column + 1);
  }
  if (node_ && node_.Mark().line >= 0) {
    return doc_->file + ":" + std::to_string(node_.Mark().line + 1) + ":" +
           std::to_string(node_.Mark().column + 1);
  }
  return doc_->file;
}

void YamlSection::fail(const std::string& key, const std::string& message) const {
  throw ScenarioError(location(key.empty() ? node_ : child(key), keyPath(key)), keyPath(key),
                      message);
}

std::string YamlSection::describe(const YAML::Node& node) {
  if (!node || !node.IsDefined()) return "nothing";
  if (node.IsNull()) return "null";
  if (node.IsScalar()) return "\"" + node.Scalar() + "\"";
  if (node.IsSequence()) return "a list";
  return "a mapping";
}

YAML::Node YamlSection::child(const std::string& key) const {
  if (!node_ || !node_.IsMap()) return YAML::Node();
  for (const auto& kv : node_) {
    if (kv.first.Scalar() == key) return kv.second;
  }
  return YAML::Node();
}

bool YamlSection::has(const std::string& key) const {
  const YAML::Node n = child(key);
  return n && n.IsDefined() && !n.IsNull();
}

double YamlSection::number(const std::string& key, double fallback, const NumberRule& rule) {
  used_.insert(key);
  if (!has(key)) return fallback;
  const YAML::Node n = child(key);
  double value = 0;
  bool ok = n.IsScalar();
  if (ok) {
    const std::string& s = n.Scalar();
    std::istringstream in(s);
    in >> value;
    ok = !in.fail() && in.eof() && std::isfinite(value);
    if (!ok && (s == ".inf" || s == "inf")) {
      value = INFINITY;
      ok = true;
    }
  }
  if (!ok || !rule.accepts(value))
    fail(key, "expected " + rule.expectation + ", got " + describe(n));
  return value;
}

int YamlSection::integer(const std::string& key, int fallback, int min_value) {
  const NumberRule rule{[min_value](double v) { return v >= min_value && std::floor(v) == v; },
                        "a whole number >= " + std::to_string(min_value)};
  return static_cast<int>(number(key, fallback, rule));
}

bool YamlSection::boolean(const std::string& key, bool fallback) {
  used_.insert(key);
  if (!has(key)) return fallback;
  const YAML::Node n = child(key);
  bool value = false;
  if (!n.IsScalar() || !YAML::convert<bool>::decode(n, value)) {
    fail(key, "expected true or false, got " + describe(n));
  }
  return value;
}

std::string YamlSection::text(const std::string& key, const std::string& fallback,
                              const std::vector<std::string>& allowed) {
  used_.insert(key);
  if (!has(key)) return fallback;
  const YAML::Node n = child(key);
  if (!n.IsScalar()) fail(key, "expected a string, got " + describe(n));
  const std::string value = n.Scalar();
  if (!allowed.empty() && std::find(allowed.begin(), allowed.end(), value) == allowed.end()) {
    std::string choices;
    for (const auto& a : allowed) choices += (choices.empty() ? "" : ", ") + a;
    fail(key, "expected one of " + choices + ", got \"" + value + "\"");
  }
  return value;
}

Eigen::Vector3d YamlSection::vector3(const std::string& key, const Eigen::Vector3d& fallback) {
  used_.insert(key);
  if (!has(key)) return fallback;
  const YAML::Node n = child(key);
  Eigen::Vector3d v;
  bool ok = n.IsSequence() && n.size() == 3;
  for (int i = 0; ok && i < 3; ++i) {
    ok = n[i].IsScalar();
    if (ok) {
      std::istringstream in(n[i].Scalar());
      in >> v[i];
      ok = !in.fail() && in.eof() && std::isfinite(v[i]);
    }
  }
  if (!ok) fail(key, "expected a list of 3 numbers [x, y, z], got " + describe(n));
  return v;
}

YamlSection YamlSection::section(const std::string& key) {
  used_.insert(key);
  return YamlSection(child(key), keyPath(key), doc_);
}

std::vector<YamlSection> YamlSection::sections(const std::string& key) {
  used_.insert(key);
  std::vector<YamlSection> out;
  if (!has(key)) return out;
  const YAML::Node n = child(key);
  if (!n.IsSequence()) fail(key, "expected a list of mappings, got " + describe(n));
  for (std::size_t i = 0; i < n.size(); ++i) {
    out.emplace_back(n[i], keyPath(key) + "." + std::to_string(i), doc_);
  }
  return out;
}

std::map<std::string, double> YamlSection::numberMap(const std::string& key) {
  YamlSection s = section(key);
  std::map<std::string, double> out;
  if (!s.node_ || !s.node_.IsMap()) return out;
  for (const auto& kv : s.node_) {
    const std::string name = kv.first.Scalar();
    out[name] = s.number(name, 0.0);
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

void YamlSection::finish() const {
  if (!node_ || !node_.IsMap()) return;
  for (const auto& kv : node_) {
    const std::string key = kv.first.Scalar();
    if (!used_.contains(key)) {
      throw ScenarioError(location(kv.first, keyPath(key)), keyPath(key),
                          "unknown key (see worlds/README.md for the schema)");
    }
  }
}

}  // namespace slungsim
