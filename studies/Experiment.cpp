#include "studies/Experiment.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "studies/ExperimentYaml.hpp"
#include "worlds/InputText.hpp"
#include "worlds/ScenarioError.hpp"
#include "worlds/ScenarioLoader.hpp"
#include "worlds/YamlText.hpp"

namespace slungsim {
namespace {

using namespace experiment_yaml;

constexpr std::size_t kMaxRuns = 10'000'000;  ///< an experiment larger than this is a typo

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

  /// Every top-level key of the document; returns the node of 'base' (undefined if absent).
  YAML::Node topLevel(const YAML::Node& root) {
    YAML::Node base_node;
    for (const auto& [k, v] : entries(root, where_, "")) {
      const std::string key = k.Scalar();
      if (key == "name" || key == "description" || key == "base") {
        if (!v.IsScalar() || v.Scalar().empty()) where_.fail(v, key, "expected a non-empty text");
        (key == "name" ? e_.name : key == "description" ? e_.description : e_.base) = v.Scalar();
        if (key == "base") base_node = v;
      } else if (key == "set") {
        set(v);
      } else if (key == "grid") {
        grid(v);
      } else if (key == "zip") {
        zip(v);
      } else if (key == "random") {
        random(v);
      } else if (key == "seeds") {
        seeds(v);
      } else if (key == "outputs") {
        outputs(v);
      } else {
        where_.fail(
            k, key,
            "unknown key (name, description, base, set, grid, zip, random, seeds, outputs)");
      }
    }
    return base_node;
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

/// The experiment file's one YAML document, a mapping.
YAML::Node experimentRoot(const std::string& yaml, const std::string& file, const Where& where) {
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
  return root;
}

/// An experiment of more than kMaxRuns runs is a typo: the error names the key that crosses it.
void checkRunCount(const Experiment& e, const YAML::Node& root, const Where& where) {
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
}

}  // namespace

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
  const YAML::Node root = experimentRoot(yaml, file, where);
  Experiment e;
  e.source_path = file;
  e.name = std::filesystem::path(file).stem().string();
  const YAML::Node base_node = Reader(e, where).topLevel(root);
  if (e.base.empty()) where.fail(root, "base", "needs 'base': a shipped world or scenario path");
  e.base_path = resolveBase(e.base, base_node, where);
  checkRunCount(e, root, where);
  return e;
}

}  // namespace slungsim
