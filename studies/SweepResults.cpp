#include "studies/SweepResults.hpp"

#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "engine/OutputFiles.hpp"
#include "engine/Telemetry.hpp"
#include "studies/SweepRunner.hpp"
#include "worlds/ScenarioError.hpp"

namespace slungsim {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

std::string readText(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Appends ",field" (GCC 12 warns falsely, -Wrestrict, about `out += "," + string`).
void addField(std::string& out, const std::string& field) {
  out += ',';
  out += field;
}

std::string cell(const Json& v) {
  if (v.is_null()) return "";
  if (v.is_number()) return formatNumber(v.get<double>());
  if (v.is_boolean()) return v.get<bool>() ? "true" : "false";
  if (v.is_string()) return csvField(v.get<std::string>());
  return csvField(v.dump());
}

/// The metrics object flattened to (column, value): 3-vectors as _x/_y/_z, nested objects with
/// their key as prefix; the per-stop list is handled by the caller.
void flatten(const Json& object, const std::string& prefix,
             std::vector<std::pair<std::string, Json>>& out) {
  for (const auto& [key, value] : object.items()) {
    if (key == "abrupt_stops") continue;
    const std::string name = prefix + key;
    if (value.is_object()) {
      flatten(value, name + "_", out);
    } else if (value.is_array() && value.size() == 3) {
      const char* axes[] = {"_x", "_y", "_z"};
      for (int i = 0; i < 3; ++i) out.emplace_back(name + axes[i], value[i]);
    } else {
      out.emplace_back(name, value);
    }
  }
}

}  // namespace

std::string csvField(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

SweepManifest makeManifest(const Experiment& e, const std::vector<SweepRun>& runs) {
  SweepManifest m;
  m.name = e.name;
  m.source = e.source_path;
  m.base = e.base;
  m.hash = experimentHash(e, runs);
  m.swept_keys = e.sweptKeys();
  m.has_seeds = !e.seeds.empty();
  m.runs = runs;
  return m;
}

std::string manifestJson(const SweepManifest& m) {
  Json j;
  j["format"] = "slungsim-sweep-1";
  j["name"] = m.name;
  j["source"] = m.source;
  j["base"] = m.base;
  j["hash"] = m.hash;
  j["swept_keys"] = m.swept_keys;
  j["has_seeds"] = m.has_seeds;
  Json runs = Json::array();
  for (const SweepRun& r : m.runs) {
    Json values = Json::array();
    for (const auto& [key, value] : r.values) values.push_back(value);
    runs.push_back({{"id", r.id}, {"index", r.index}, {"values", values}, {"seed", r.seed}});
  }
  j["runs"] = runs;
  return j.dump(1) + "\n";
}

SweepManifest readManifest(const std::string& path) {
  if (!fs::is_regular_file(path)) {
    throw ScenarioError(path, "", "not a sweep folder (no experiment.json)");
  }
  SweepManifest m;
  try {
    const Json j = Json::parse(readText(path));
    if (j.at("format") != "slungsim-sweep-1") throw std::runtime_error("unknown format");
    m.name = j.at("name");
    m.source = j.at("source");
    m.base = j.at("base");
    m.hash = j.at("hash");
    m.swept_keys = j.at("swept_keys").get<std::vector<std::string>>();
    m.has_seeds = j.at("has_seeds");
    for (const Json& r : j.at("runs")) {
      SweepRun run;
      run.id = r.at("id");
      run.index = r.at("index");
      run.seed = r.at("seed");
      run.has_seed = m.has_seeds;
      const Json& values = r.at("values");
      for (std::size_t i = 0; i < m.swept_keys.size(); ++i) {
        run.values.emplace_back(m.swept_keys[i], values.at(i).get<std::string>());
      }
      m.runs.push_back(std::move(run));
    }
  } catch (const std::exception& e) {
    throw ScenarioError(path, "", std::string("not a valid sweep experiment.json: ") + e.what());
  }
  return m;
}

std::string manifestCsv(const SweepManifest& m) {
  std::string out = "id,index";
  for (const std::string& k : m.swept_keys) addField(out, csvField(k));
  if (m.has_seeds) out += ",seed";
  out += "\n";
  for (const SweepRun& r : m.runs) {
    out += r.id + "," + std::to_string(r.index);
    for (const auto& [key, value] : r.values) addField(out, csvField(value));
    if (m.has_seeds) addField(out, std::to_string(r.seed));
    out += "\n";
  }
  return out;
}

std::string resultsCsv(const SweepManifest& m, const std::vector<std::string>& summaries) {
  std::vector<Json> parsed;
  parsed.reserve(summaries.size());
  std::size_t max_stops = 0;
  for (const std::string& s : summaries) {
    parsed.push_back(Json::parse(s));
    max_stops = std::max(max_stops, parsed.back()["metrics"]["abrupt_stops"].size());
  }
  // Columns: the union of every summary's metric names, in first-seen order.
  std::vector<std::string> metric_columns;
  std::set<std::string> seen;
  std::vector<std::map<std::string, Json>> rows(parsed.size());
  std::vector<std::string> stop_fields;
  for (std::size_t i = 0; i < parsed.size(); ++i) {
    std::vector<std::pair<std::string, Json>> flat;
    flatten(parsed[i]["metrics"], "", flat);
    if (parsed[i].contains("warnings")) flatten(parsed[i]["warnings"], "warnings_", flat);
    for (auto& [name, value] : flat) {
      if (seen.insert(name).second) metric_columns.push_back(name);
      rows[i][name] = value;
    }
    const Json& stops = parsed[i]["metrics"]["abrupt_stops"];
    for (std::size_t k = 0; k < stops.size(); ++k) {
      for (const auto& [field, value] : stops[k].items()) {
        if (k == 0 &&
            std::find(stop_fields.begin(), stop_fields.end(), field) == stop_fields.end()) {
          stop_fields.push_back(field);
        }
        rows[i]["stop" + std::to_string(k + 1) + "_" + field] = value;
      }
    }
  }
  for (std::size_t k = 1; k <= max_stops; ++k) {
    for (const std::string& f : stop_fields)
      metric_columns.push_back("stop" + std::to_string(k) + "_" + f);
  }
  std::string out = "id,index";
  for (const std::string& k : m.swept_keys) addField(out, csvField(k));
  out += ",seed,status,simulated_time_s";
  for (const std::string& c : metric_columns) addField(out, c);
  out += "\n";
  for (std::size_t i = 0; i < parsed.size(); ++i) {
    const SweepRun& r = m.runs[i];
    out += r.id + "," + std::to_string(r.index);
    for (const auto& [key, value] : r.values) addField(out, csvField(value));
    addField(out, cell(parsed[i]["seed"]));
    addField(out, cell(parsed[i]["status"]));
    addField(out, cell(parsed[i]["simulated_time_s"]));
    for (const std::string& c : metric_columns) {
      auto it = rows[i].find(c);
      addField(out, (it == rows[i].end() ? std::string() : cell(it->second)));
    }
    out += "\n";
  }
  return out;
}

MergeReport mergeSweeps(const std::vector<std::string>& dirs, const std::string& out_dir) {
  if (dirs.empty()) throw ScenarioError("sweep merge", "", "give at least one sweep folder");
  std::vector<SweepManifest> manifests;
  for (const std::string& d : dirs) {
    manifests.push_back(readManifest((fs::path(d) / "experiment.json").string()));
    if (manifests.back().hash != manifests.front().hash) {
      throw ScenarioError(d, "",
                          "holds another experiment (hash " + manifests.back().hash + ", '" +
                              manifests.back().name + "') than " + dirs.front() + " (hash " +
                              manifests.front().hash + ", '" + manifests.front().name +
                              "'); refusing to mix them");
    }
  }
  const SweepManifest& m = manifests.front();
  MergeReport report;
  std::vector<std::string> summaries;
  for (const SweepRun& run : m.runs) {
    std::vector<std::string> found;
    for (const std::string& d : dirs) {
      if (runIsComplete(d, run, m.hash)) found.push_back(d);
    }
    // The same folder named twice is one copy, not a duplicate.
    std::set<std::string> distinct;
    for (const std::string& d : found) distinct.insert(fs::weakly_canonical(d).string());
    if (found.empty()) {
      report.missing.push_back(run.id);
      continue;
    }
    if (distinct.size() > 1) report.duplicated.push_back(run.id);
    summaries.push_back(readText(fs::path(found.front()) / "runs" / run.id / "summary.json"));
  }
  if (!report.missing.empty()) return report;
  fs::create_directories(out_dir);
  const std::string out = (fs::path(out_dir) / "results.csv").string();
  writeFileAtomically(out, resultsCsv(m, summaries));
  if (!fs::exists(fs::path(out_dir) / "experiment.json")) {
    writeFileAtomically((fs::path(out_dir) / "experiment.json").string(), manifestJson(m));
    writeFileAtomically((fs::path(out_dir) / "manifest.csv").string(), manifestCsv(m));
  }
  report.results_path = out;
  return report;
}

}  // namespace slungsim
