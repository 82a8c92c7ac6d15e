#include "studies/SweepResults.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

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

/// The table cell of one number of a summary (a metric, a warning, the seed, the simulated
/// time): empty for null (a metric of something that never happened), else the shortest text
/// that reads back to the same double. Anything else (text, true/false, a list, a number too
/// large for a double) is no value a run writes: an error naming the file, the key and the value.
std::string numberCell(const Json& v, const std::string& file, const std::string& key) {
  if (v.is_null()) return "";
  // A warning's flag (warnings.rotor_saturation, ...) is a yes/no: 1 or 0 in the table.
  if (v.is_boolean() && key.rfind("warnings.", 0) == 0) return v.get<bool>() ? "1" : "0";
  if (v.is_number() && std::isfinite(v.get<double>())) return formatNumber(v.get<double>());
  throw ScenarioError(file, key,
                      "expected a number or null, got " + v.dump() +
                          " (not what a run writes: remove the run's folder and run the sweep "
                          "again with --resume)");
}

/// One number of a summary headed for the table: its column, its key in the file, its value.
struct Field {
  std::string column, key;
  Json value;
};

/// An object of numbers flattened to fields: 3-vectors as _x/_y/_z, nested objects with their
/// key as prefix; the per-stop list is handled by the caller.
void flatten(const Json& object, const std::string& column_prefix, const std::string& key_prefix,
             const std::string& file, std::vector<Field>& out) {
  if (!object.is_object()) {
    throw ScenarioError(file, key_prefix.substr(0, key_prefix.size() - 1),
                        "expected an object, got " + object.dump());
  }
  for (const auto& [key, value] : object.items()) {
    // the per-stop list is the caller's; the warnings' per-rotor lists stay in summary.json
    if (key == "abrupt_stops" || (key_prefix == "warnings." && key == "rotors")) continue;
    const std::string column = column_prefix + key, path = key_prefix + key;
    if (value.is_object()) {
      flatten(value, column + "_", path + ".", file, out);
    } else if (value.is_array() && value.size() == 3) {
      const char* axes[] = {"_x", "_y", "_z"};
      for (int i = 0; i < 3; ++i) {
        out.push_back({column + axes[i], path + "[" + std::to_string(i) + "]", value[i]});
      }
    } else {
      out.push_back({column, path, value});
    }
  }
}

/// Every number of one summary that goes into its row: metrics, warnings, then each abrupt
/// stop's fields as stop<k>_<field>. Throws ScenarioError (file, key) for a malformed block.
std::vector<Field> summaryFields(const Json& summary, const std::string& file) {
  std::vector<Field> fields;
  const Json& metrics = summary.contains("metrics") ? summary.at("metrics") : Json();
  flatten(metrics, "", "metrics.", file, fields);
  if (summary.contains("warnings")) {
    flatten(summary.at("warnings"), "warnings_", "warnings.", file, fields);
  }
  if (!metrics.contains("abrupt_stops")) return fields;
  const Json& stops = metrics.at("abrupt_stops");
  if (!stops.is_array()) {
    throw ScenarioError(file, "metrics.abrupt_stops", "expected a list, got " + stops.dump());
  }
  for (std::size_t k = 0; k < stops.size(); ++k) {
    const std::string stop = "metrics.abrupt_stops[" + std::to_string(k) + "]";
    if (!stops[k].is_object()) {
      throw ScenarioError(file, stop, "expected an object, got " + stops[k].dump());
    }
    for (const auto& [field, value] : stops[k].items()) {
      fields.push_back({"stop" + std::to_string(k + 1) + "_" + field, stop + "." + field, value});
    }
  }
  return fields;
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

RunSummary readRunSummary(const std::string& out_dir, const SweepRun& run,
                          const std::string& hash) {
  RunSummary r;
  r.path = (fs::path(out_dir) / "runs" / run.id / "summary.json").string();
  std::error_code ec;
  if (!fs::exists(r.path, ec)) return r;
  r.state = RunSummary::State::Corrupt;
  if (!fs::is_regular_file(r.path, ec)) {
    r.reason = "not a regular file";
    return r;
  }
  r.text = readText(r.path);
  Json j;
  try {
    j = Json::parse(r.text);
  } catch (const Json::exception& error) {
    r.reason = error.what();
    return r;
  }
  auto label = [&](const char* key) -> std::string {
    const Json* labels = j.is_object() && j.contains("labels") ? &j.at("labels") : nullptr;
    if (!labels || !labels->is_object() || !labels->contains(key)) return "none";
    return labels->at(key).is_string() ? labels->at(key).get<std::string>()
                                       : labels->at(key).dump();
  };
  if (label("run_id") != run.id || label("experiment_hash") != hash) {
    r.reason = "not this run's summary (labels.run_id " + label("run_id") +
               ", labels.experiment_hash " + label("experiment_hash") + "; expected " + run.id +
               ", " + hash + ")";
  } else if (!j.contains("status") || !j.at("status").is_string()) {
    r.reason = "no status";
  } else {
    r.state = RunSummary::State::Complete;
  }
  if (r.state != RunSummary::State::Complete) r.text.clear();
  return r;
}

void checkSummaryValues(const RunSummary& summary) {
  const Json j = Json::parse(summary.text);
  for (const char* key : {"seed", "simulated_time_s"}) {
    (void)numberCell(j.contains(key) ? j.at(key) : Json(), summary.path, key);
  }
  for (const Field& f : summaryFields(j, summary.path))
    (void)numberCell(f.value, summary.path, f.key);
}

std::string resultsCsv(const SweepManifest& m, const std::vector<RunSummary>& summaries) {
  // Columns: the union of every summary's metric names in first-seen order, then the stops'.
  std::vector<std::string> metric_columns, stop_fields;
  std::set<std::string> seen;
  std::vector<std::map<std::string, std::string>> rows(summaries.size());
  std::vector<std::array<std::string, 3>> fixed(summaries.size());  // seed, status, time
  std::size_t max_stops = 0;
  for (std::size_t i = 0; i < summaries.size(); ++i) {
    const std::string& file = summaries[i].path;
    const Json j = Json::parse(summaries[i].text);
    auto number = [&](const char* key) {
      return numberCell(j.contains(key) ? j.at(key) : Json(), file, key);
    };
    fixed[i] = {number("seed"), csvField(j.at("status").get<std::string>()),
                number("simulated_time_s")};
    for (const Field& f : summaryFields(j, file)) {
      rows[i][f.column] = numberCell(f.value, file, f.key);
      const bool is_stop = f.key.rfind("metrics.abrupt_stops[", 0) == 0;
      if (!is_stop && seen.insert(f.column).second) metric_columns.push_back(f.column);
      if (is_stop && f.key.rfind("metrics.abrupt_stops[0].", 0) == 0) {
        const std::string field = f.key.substr(f.key.rfind('.') + 1);
        if (std::find(stop_fields.begin(), stop_fields.end(), field) == stop_fields.end()) {
          stop_fields.push_back(field);
        }
      }
    }
    max_stops = std::max(max_stops, j.at("metrics").value("abrupt_stops", Json::array()).size());
  }
  for (std::size_t k = 1; k <= max_stops; ++k) {
    for (const std::string& f : stop_fields) {
      metric_columns.push_back("stop" + std::to_string(k) + "_" + f);
    }
  }
  std::string out = "id,index";
  for (const std::string& k : m.swept_keys) addField(out, csvField(k));
  out += ",seed,status,simulated_time_s";
  for (const std::string& c : metric_columns) addField(out, c);
  out += "\n";
  for (std::size_t i = 0; i < summaries.size(); ++i) {
    const SweepRun& r = m.runs[i];
    out += r.id + "," + std::to_string(r.index);
    for (const auto& [key, value] : r.values) addField(out, csvField(value));
    for (const std::string& f : fixed[i]) addField(out, f);
    for (const std::string& c : metric_columns) {
      auto it = rows[i].find(c);
      addField(out, it == rows[i].end() ? std::string() : it->second);
    }
    out += "\n";
  }
  return out;
}

std::vector<SummaryNumber> summaryNumbers(const std::string& text, const std::string& file) {
  Json j;
  try {
    j = Json::parse(text);
  } catch (const Json::exception& e) {
    throw ScenarioError(file, "", std::string("not valid JSON (") + e.what() + ")");
  }
  if (!j.is_object()) throw ScenarioError(file, "", "expected a JSON object, got " + j.dump());
  std::vector<SummaryNumber> out;
  for (const Field& f : summaryFields(j, file)) {
    const std::string cell = numberCell(f.value, file, f.key);  // checks it, as the table does
    std::optional<double> value;
    if (!cell.empty())
      value = f.value.is_boolean() ? (f.value.get<bool>() ? 1.0 : 0.0) : f.value.get<double>();
    out.push_back({f.column, f.key, value});
  }
  return out;
}

}  // namespace slungsim
