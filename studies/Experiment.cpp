#include "studies/Experiment.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <set>
#include <sstream>

#include "engine/Telemetry.hpp"
#include "worlds/InputText.hpp"
#include "worlds/ScenarioError.hpp"
#include "worlds/ScenarioLoader.hpp"
#include "worlds/YamlText.hpp"

namespace slungsim {
namespace {

constexpr std::size_t kMaxRuns = 10'000'000;  ///< an experiment larger than this is a typo

/// Positioned errors for one experiment file.
class Where {
 public:
  explicit Where(std::string file) : file_(std::move(file)) {}
  std::string at(const YAML::Node& node) const {
    if (node && node.Mark().line >= 0) {
      return positionText(file_, node.Mark().line, node.Mark().column);
    }
    return file_;
  }
  [[noreturn]] void fail(const YAML::Node& node, const std::string& key,
                         const std::string& message) const {
    throw ScenarioError(at(node), key, message);
  }
  const std::string& file() const { return file_; }

 private:
  std::string file_;
};

std::string describe(const YAML::Node& n) {
  if (!n || !n.IsDefined()) return "nothing";
  if (n.IsNull()) return "null";
  if (n.IsScalar()) return "\"" + n.Scalar() + "\"";
  return n.IsSequence() ? "a list" : "a mapping";
}

/// The --set text of a value node: scalars as written, lists and mappings in flow style.
std::string valueText(const YAML::Node& n) {
  if (n.IsScalar()) return n.Scalar();
  YAML::Emitter out;
  out << YAML::Flow << n;
  return out.c_str();
}

/// The (key node, value node) pairs of a mapping, rejecting duplicate keys.
std::vector<std::pair<YAML::Node, YAML::Node>> entries(const YAML::Node& map, const Where& where,
                                                       const std::string& path) {
  if (!map.IsMap()) where.fail(map, path, "expected a mapping, got " + describe(map));
  std::vector<std::pair<YAML::Node, YAML::Node>> out;
  std::map<std::string, YAML::Node> seen;
  for (const auto& kv : map) {
    const std::string key = kv.first.Scalar();
    if (auto it = seen.find(key); it != seen.end()) {
      where.fail(kv.first, path.empty() ? key : path + "." + key,
                 "duplicate key (first at " + where.at(it->second) + ")");
    }
    seen.emplace(key, kv.first);
    out.emplace_back(kv.first, kv.second);
  }
  return out;
}

std::uint64_t parseUnsigned(const YAML::Node& n, const Where& where, const std::string& key,
                            std::uint64_t max_value) {
  const std::string s = n.IsScalar() ? n.Scalar() : "";
  std::uint64_t v = 0;
  bool ok = !s.empty() && s.size() <= 20 &&
            std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
  if (ok) {
    std::istringstream in(s);
    ok = static_cast<bool>(in >> v) && v <= max_value;
  }
  if (!ok) {
    where.fail(
        n, key,
        "expected a whole number in [0, " + std::to_string(max_value) + "], got " + describe(n));
  }
  return v;
}

double parseNumber(const YAML::Node& n, const Where& where, const std::string& key) {
  double v = 0.0;
  bool ok = n.IsScalar();
  if (ok) {
    std::istringstream in(n.Scalar());
    in >> v;
    ok = !in.fail() && in.eof() && std::isfinite(v);
  }
  if (!ok) where.fail(n, key, "expected a finite number, got " + describe(n));
  return v;
}

void checkKeyPath(const YAML::Node& n, const Where& where, const std::string& context) {
  const std::string key = n.Scalar();
  const bool ok = !key.empty() && key.front() != '.' && key.back() != '.' &&
                  key.find("..") == std::string::npos &&
                  std::all_of(key.begin(), key.end(), [](char c) {
                    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.';
                  });
  if (!ok) where.fail(n, context, "'" + key + "' is not a key path like payload.mass_kg");
}

std::vector<std::string> valueList(const YAML::Node& n, const Where& where,
                                   const std::string& key) {
  if (!n.IsSequence() || n.size() == 0) {
    where.fail(n, key, "expected a non-empty list of values, got " + describe(n));
  }
  std::vector<std::string> values;
  for (const auto& v : n) {
    if (!v.IsDefined() || v.IsNull()) where.fail(v, key, "a value may not be empty or null");
    values.push_back(valueText(v));
  }
  return values;
}

/// What a value stands for, to find one listed twice: a number by the double the scenario loader
/// reads from it (0.1, 0.10 and 1e-1 are one value), lists and mappings entry by entry, any
/// other text as written.
std::string canonicalValue(const YAML::Node& n) {
  if (n.IsScalar()) {
    std::istringstream in(n.Scalar());
    double v = 0.0;
    in >> v;
    if (!in.fail() && in.eof() && std::isfinite(v)) return "n:" + formatNumber(v);
    return "t:" + n.Scalar();
  }
  std::string out = n.IsMap() ? "{" : "[";
  for (auto it = n.begin(); it != n.end(); ++it) {
    out += n.IsMap() ? canonicalValue(it->first) + ":" + canonicalValue(it->second)
                     : canonicalValue(*it);
    out += ",";
  }
  return out + (n.IsMap() ? "}" : "]");
}

/// A grid list that names one value twice would make identical runs: the error names both.
void rejectRepeatedValues(const YAML::Node& list, const Where& where, const std::string& key) {
  std::map<std::string, YAML::Node> first;
  for (const auto& v : list) {
    const auto [it, fresh] = first.emplace(canonicalValue(v), v);
    if (!fresh) {
      where.fail(v, key,
                 "value " + valueText(v) + " is listed twice (as " + valueText(it->second) +
                     " at " + where.at(it->second) + "): the runs would be identical");
    }
  }
}

/// Zipped lists advance together: two positions with the same values in every list of the
/// group would make identical runs.
void rejectRepeatedZipEntries(const std::vector<YAML::Node>& lists, const Where& where,
                              const std::string& key) {
  std::map<std::string, std::size_t> first;
  for (std::size_t i = 0; i < lists.front().size(); ++i) {
    std::string entry;
    for (const YAML::Node& list : lists) entry += canonicalValue(list[i]) + ";";
    const auto [it, fresh] = first.emplace(entry, i);
    if (!fresh) {
      where.fail(lists.front()[i], key,
                 "entry " + std::to_string(i + 1) + " of the group repeats entry " +
                     std::to_string(it->second + 1) + " (at " +
                     where.at(lists.front()[it->second]) +
                     ") in every list: the runs would be identical");
    }
  }
}

class Reader {
 public:
  Reader(Experiment& e, const Where& where) : e_(e), where_(where) {}

  void noteKey(const YAML::Node& key_node, const std::string& context) {
    checkKeyPath(key_node, where_, context);
    const std::string key = key_node.Scalar();
    if (key == "seed" && context != "set") {
      where_.fail(key_node, context + "." + key, "sweep seeds with the top-level 'seeds' key");
    }
    if (auto it = e_.key_locations.find(key); it != e_.key_locations.end()) {
      where_.fail(key_node, context + "." + key,
                  "key '" + key + "' is already set or swept at " + it->second);
    }
    e_.key_locations[key] = where_.at(key_node);
  }

  void set(const YAML::Node& n) {
    for (const auto& [k, v] : entries(n, where_, "set")) {
      noteKey(k, "set");
      if (!v.IsDefined() || v.IsNull()) where_.fail(v, "set." + k.Scalar(), "empty value");
      e_.fixed_set.push_back(k.Scalar() + "=" + valueText(v));
    }
  }

  void grid(const YAML::Node& n) {
    for (const auto& [k, v] : entries(n, where_, "grid")) {
      noteKey(k, "grid");
      e_.grid.push_back({k.Scalar(), valueList(v, where_, "grid." + k.Scalar())});
      rejectRepeatedValues(v, where_, "grid." + k.Scalar());
    }
    if (e_.grid.empty()) where_.fail(n, "grid", "an empty grid sweeps nothing");
  }

  void zip(const YAML::Node& n) {
    if (!n.IsSequence() || n.size() == 0) {
      where_.fail(n, "zip", "expected a list of groups (mappings of key: [values])");
    }
    for (const auto& group_node : n) {
      std::vector<SweptKey> group;
      std::vector<YAML::Node> lists;
      for (const auto& [k, v] : entries(group_node, where_, "zip")) {
        noteKey(k, "zip");
        group.push_back({k.Scalar(), valueList(v, where_, "zip." + k.Scalar())});
        if (group.back().values.size() != group.front().values.size()) {
          where_.fail(v, "zip." + k.Scalar(),
                      "has " + std::to_string(group.back().values.size()) + " values but '" +
                          group.front().key + "' in the same group has " +
                          std::to_string(group.front().values.size()));
        }
        lists.push_back(v);
      }
      if (group.empty()) where_.fail(group_node, "zip", "an empty group sweeps nothing");
      rejectRepeatedZipEntries(lists, where_, "zip." + group.front().key);
      e_.zip.push_back(std::move(group));
    }
  }

  RandomKey distribution(const std::string& key, const YAML::Node& spec) {
    const auto fields = entries(spec, where_, "random.keys." + key);
    if (fields.size() != 1) {
      where_.fail(spec, "random.keys." + key,
                  "expected exactly one of uniform, log_uniform, normal, choice");
    }
    const auto& [kind_node, args] = fields.front();
    const std::string kind = kind_node.Scalar(), path = "random.keys." + key + "." + kind;
    RandomKey r;
    r.key = key;
    if (kind == "choice") {
      r.kind = RandomKey::Kind::Choice;
      r.choices = valueList(args, where_, path);
      return r;
    }
    if (!args.IsSequence() || args.size() != 2) {
      where_.fail(args, path, "expected a list of two numbers, got " + describe(args));
    }
    r.a = parseNumber(args[0], where_, path);
    r.b = parseNumber(args[1], where_, path);
    if (kind == "uniform") {
      r.kind = RandomKey::Kind::Uniform;
      if (!(r.a < r.b)) where_.fail(args, path, "expected [a, b] with a < b");
    } else if (kind == "log_uniform") {
      r.kind = RandomKey::Kind::LogUniform;
      if (!(r.a > 0 && r.a < r.b)) where_.fail(args, path, "expected [a, b] with 0 < a < b");
    } else if (kind == "normal") {
      r.kind = RandomKey::Kind::Normal;
      if (!(r.b > 0)) where_.fail(args, path, "expected [mean, sd] with sd > 0");
    } else {
      where_.fail(kind_node, "random.keys." + key,
                  "unknown distribution '" + kind + "' (uniform, log_uniform, normal, choice)");
    }
    return r;
  }

  void random(const YAML::Node& n) {
    bool have_count = false;
    for (const auto& [k, v] : entries(n, where_, "random")) {
      const std::string key = k.Scalar();
      if (key == "count") {
        e_.random_count = static_cast<int>(parseUnsigned(v, where_, "random.count", kMaxRuns));
        if (e_.random_count < 1) where_.fail(v, "random.count", "expected at least 1 draw");
        have_count = true;
      } else if (key == "seed") {
        e_.random_seed = parseUnsigned(v, where_, "random.seed", UINT64_MAX);
      } else if (key == "keys") {
        for (const auto& [rk, spec] : entries(v, where_, "random.keys")) {
          noteKey(rk, "random.keys");
          e_.random.push_back(distribution(rk.Scalar(), spec));
        }
      } else {
        where_.fail(k, "random." + key, "unknown key (count, seed, keys)");
      }
    }
    if (!have_count) where_.fail(n, "random", "needs 'count'");
    if (e_.random.empty()) where_.fail(n, "random", "needs 'keys' with at least one key");
  }

  void seeds(const YAML::Node& n) {
    if (n.IsScalar()) {
      const std::uint64_t count = parseUnsigned(n, where_, "seeds", kMaxRuns);
      if (count < 1) where_.fail(n, "seeds", "expected a count >= 1 or a list of seeds");
      for (std::uint64_t s = 1; s <= count; ++s) e_.seeds.push_back(s);
      return;
    }
    if (!n.IsSequence() || n.size() == 0) {
      where_.fail(n, "seeds", "expected a count >= 1 or a non-empty list of seeds");
    }
    std::set<std::uint64_t> unique;
    for (const auto& s : n) {
      e_.seeds.push_back(parseUnsigned(s, where_, "seeds", UINT64_MAX));
      if (!unique.insert(e_.seeds.back()).second) where_.fail(s, "seeds", "seed listed twice");
    }
  }

  void outputs(const YAML::Node& n) {
    std::vector<YAML::Node> items;
    if (n.IsScalar()) {
      items.push_back(n);
    } else if (n.IsSequence() && n.size() > 0) {
      for (const auto& i : n) items.push_back(i);
    } else {
      where_.fail(n, "outputs", "expected summary, telemetry, or a list of them");
    }
    for (const auto& i : items) {
      const std::string v = i.IsScalar() ? i.Scalar() : "";
      if (v == "telemetry") {
        e_.keep_telemetry = true;
      } else if (v != "summary") {
        where_.fail(i, "outputs", "expected summary or telemetry, got " + describe(i));
      }
    }
  }

 private:
  Experiment& e_;
  const Where& where_;
};

/// The scenario file `base` names: a path (it has a '/' or ends in .yaml) relative to the
/// experiment file (else, as before, to the working folder), or a shipped world's name. A base
/// that names nothing is an error at its position in the experiment file.
std::string resolveBase(const std::string& base, const YAML::Node& node, const Where& where) {
  namespace fs = std::filesystem;
  const bool is_path = base.find('/') != std::string::npos || fs::path(base).extension() == ".yaml";
  if (is_path) {
    const fs::path beside = fs::path(where.file()).parent_path() / base;
    std::error_code ec;
    if (fs::is_regular_file(beside, ec)) return beside.string();
    if (fs::is_regular_file(base, ec)) return base;
    where.fail(node, "base",
               "no scenario file " + printable(beside.string()) +
                   " (a relative path is relative to the experiment file)");
  }
  try {
    return ScenarioLoader::resolve(base);
  } catch (const ScenarioError& error) {
    where.fail(node, "base", error.what());
  }
}

}  // namespace

std::vector<std::string> Experiment::sweptKeys() const {
  std::vector<std::string> keys;
  for (const SweptKey& k : grid) keys.push_back(k.key);
  for (const auto& group : zip) {
    for (const SweptKey& k : group) keys.push_back(k.key);
  }
  for (const RandomKey& k : random) keys.push_back(k.key);
  return keys;
}

Experiment ExperimentLoader::loadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in || std::filesystem::is_directory(path)) {
    throw ScenarioError(path, "", "cannot open experiment file (no such file or not readable)");
  }
  std::ostringstream text;
  text << in.rdbuf();
  return loadString(text.str(), path);
}

Experiment ExperimentLoader::loadString(const std::string& yaml, const std::string& file) {
  const Where where(file);
  const YamlText parsed = parseYamlText(yaml, YamlOrigin::file(file, "experiment files"));
  if (parsed.documents == 0) throw ScenarioError(file, "", "the file is empty");
  if (parsed.documents > 1) {
    throw ScenarioError(positionText(file, parsed.second_line0, parsed.second_column0), "",
                        "expected one YAML document, found " + std::to_string(parsed.documents) +
                            " (the second starts here)");
  }
  const YAML::Node root = parsed.root;
  if (!root.IsMap())
    where.fail(root, "", "expected a mapping at the top level, got " + describe(root));
  Experiment e;
  e.source_path = file;
  e.name = std::filesystem::path(file).stem().string();
  Reader read(e, where);
  YAML::Node base_node;
  for (const auto& [k, v] : entries(root, where, "")) {
    const std::string key = k.Scalar();
    if (key == "name" || key == "description" || key == "base") {
      if (!v.IsScalar() || v.Scalar().empty()) where.fail(v, key, "expected a non-empty text");
      (key == "name" ? e.name : key == "description" ? e.description : e.base) = v.Scalar();
      if (key == "base") base_node = v;
    } else if (key == "set") {
      read.set(v);
    } else if (key == "grid") {
      read.grid(v);
    } else if (key == "zip") {
      read.zip(v);
    } else if (key == "random") {
      read.random(v);
    } else if (key == "seeds") {
      read.seeds(v);
    } else if (key == "outputs") {
      read.outputs(v);
    } else {
      where.fail(k, key,
                 "unknown key (name, description, base, set, grid, zip, random, seeds, outputs)");
    }
  }
  if (e.base.empty()) where.fail(root, "base", "needs 'base': a shipped world or scenario path");
  e.base_path = resolveBase(e.base, base_node, where);
  std::size_t runs = std::max<std::size_t>(1, e.seeds.size());
  auto multiply = [&](std::size_t n, const std::string& what) {
    if (runs > kMaxRuns / std::max<std::size_t>(n, 1)) {
      where.fail(root, what, "the experiment has more than " + std::to_string(kMaxRuns) + " runs");
    }
    runs *= n;
  };
  for (const SweptKey& k : e.grid) multiply(k.values.size(), "grid." + k.key);
  for (const auto& g : e.zip) multiply(g.front().values.size(), "zip." + g.front().key);
  if (e.random_count > 0) multiply(static_cast<std::size_t>(e.random_count), "random.count");
  return e;
}

std::string stableHash(const std::string& text) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : text) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  // FNV-1a alone changes few output bits for a change near the end (ids of neighbouring runs
  // would look alike); MurmurHash3's finaliser spreads them.
  h ^= h >> 33;
  h *= 0xff51afd7ed558ccdULL;
  h ^= h >> 33;
  h *= 0xc4ceb9fe1a85ec53ULL;
  h ^= h >> 33;
  char out[17];
  std::snprintf(out, sizeof(out), "%016llx", static_cast<unsigned long long>(h));
  return out;
}

namespace {

/// Draws in [0, 1) from the top 53 bits: the same numbers on every platform, which the
/// standard distributions do not promise.
double unit(std::mt19937_64& rng) {
  return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

std::string draw(const RandomKey& r, std::mt19937_64& rng) {
  constexpr double kTwoPi = 6.283185307179586476925;
  switch (r.kind) {
    case RandomKey::Kind::Uniform:
      return formatNumber(r.a + (r.b - r.a) * unit(rng));
    case RandomKey::Kind::LogUniform:
      return formatNumber(std::exp(std::log(r.a) + (std::log(r.b) - std::log(r.a)) * unit(rng)));
    case RandomKey::Kind::Normal: {
      const double u1 = unit(rng), u2 = unit(rng);  // Box-Muller
      return formatNumber(r.a + r.b * std::sqrt(-2.0 * std::log(1.0 - u1)) * std::cos(kTwoPi * u2));
    }
    case RandomKey::Kind::Choice: {
      const auto n = r.choices.size();
      return r.choices[std::min(n - 1, static_cast<std::size_t>(unit(rng) * n))];
    }
  }
  return {};
}

/// Every combination of the given dimensions (first slowest); each dimension is a list of
/// assignments sets.
using Assignment = std::vector<std::pair<std::string, std::string>>;
std::vector<Assignment> cartesian(const std::vector<std::vector<Assignment>>& dims) {
  std::vector<Assignment> out{{}};
  for (const auto& dim : dims) {
    std::vector<Assignment> next;
    next.reserve(out.size() * dim.size());
    for (const Assignment& prefix : out) {
      for (const Assignment& choice : dim) {
        Assignment a = prefix;
        a.insert(a.end(), choice.begin(), choice.end());
        next.push_back(std::move(a));
      }
    }
    out = std::move(next);
  }
  return out;
}

}  // namespace

std::vector<SweepRun> expandRuns(const Experiment& e) {
  std::vector<std::vector<Assignment>> dims;
  for (const SweptKey& k : e.grid) {
    std::vector<Assignment> dim;
    for (const std::string& v : k.values) dim.push_back({{k.key, v}});
    dims.push_back(std::move(dim));
  }
  for (const auto& group : e.zip) {
    std::vector<Assignment> dim(group.front().values.size());
    for (const SweptKey& k : group) {
      for (std::size_t i = 0; i < k.values.size(); ++i) dim[i].push_back({k.key, k.values[i]});
    }
    dims.push_back(std::move(dim));
  }
  if (e.random_count > 0) {
    std::mt19937_64 rng(e.random_seed);
    std::vector<Assignment> draws(static_cast<std::size_t>(e.random_count));
    for (Assignment& a : draws) {
      for (const RandomKey& r : e.random) a.push_back({r.key, draw(r, rng)});
    }
    dims.push_back(std::move(draws));
  }
  const std::vector<Assignment> points = cartesian(dims);
  std::vector<SweepRun> runs;
  const std::size_t replicates = std::max<std::size_t>(1, e.seeds.size());
  runs.reserve(points.size() * replicates);
  for (const Assignment& point : points) {
    for (std::size_t s = 0; s < replicates; ++s) {
      SweepRun run;
      run.index = runs.size();
      run.values = point;
      run.overrides = e.fixed_set;
      for (const auto& [key, value] : point) run.overrides.push_back(key + "=" + value);
      if (!e.seeds.empty()) {
        run.has_seed = true;
        run.seed = e.seeds[s];
        run.overrides.push_back("seed=" + std::to_string(run.seed));
      }
      std::string identity = e.base;
      for (const std::string& o : run.overrides) identity += "\n" + o;
      run.id = stableHash(identity);
      runs.push_back(std::move(run));
    }
  }
  return runs;
}

std::string experimentHash(const Experiment& e, const std::vector<SweepRun>& runs) {
  std::string all = e.base + (e.keep_telemetry ? "\ntelemetry" : "\nsummary");
  for (const SweepRun& r : runs) all += "\n" + r.id;
  return stableHash(all);
}

}  // namespace slungsim
