#include "studies/SweepResults.hpp"

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstring>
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

ResultRow resultRow(const SweepRun& run, const std::string& text, const std::string& file) {
  const Json j = Json::parse(text);
  auto number = [&](const char* key) {
    return numberCell(j.contains(key) ? j.at(key) : Json(), file, key);
  };
  ResultRow row;
  row.index = run.index;
  row.id = run.id;
  for (const auto& [key, value] : run.values) row.values.push_back(value);
  row.seed = number("seed");
  row.status = j.at("status").get<std::string>();
  row.simulated_time_s = number("simulated_time_s");
  for (const Field& f : summaryFields(j, file)) {
    const std::string cell = numberCell(f.value, file, f.key);
    constexpr const char* kStops = "metrics.abrupt_stops[";
    if (f.key.rfind(kStops, 0) != 0) {
      row.cells.emplace_back(f.column, cell);
      continue;
    }
    // metrics.abrupt_stops[k].field
    const std::size_t k = std::stoul(f.key.substr(std::strlen(kStops)));
    if (row.stops.size() <= k) row.stops.resize(k + 1);
    row.stops[k].emplace_back(f.key.substr(f.key.rfind('.') + 1), cell);
  }
  // a stop with no fields still counts (summaryFields checked the list)
  const Json& metrics = j.at("metrics");
  if (metrics.contains("abrupt_stops")) {
    row.stops.resize(std::max(row.stops.size(), metrics.at("abrupt_stops").size()));
  }
  return row;
}

namespace {

/// The columns after the fixed ones: every metric name in first-seen order, then stop<k>_<f>
/// for k up to the most stops of any row and the fields of the first stops in first-seen order.
class MetricColumns {
 public:
  void add(const ResultRow& row) {
    if (!(row.cells.size() == last_.size() &&
          std::equal(row.cells.begin(), row.cells.end(), last_.begin(),
                     [](const auto& a, const std::string& b) { return a.first == b; }))) {
      last_.clear();
      for (const auto& [column, cell] : row.cells) {
        last_.push_back(column);
        if (seen_.insert(column).second) metric_.push_back(column);
      }
    }
    max_stops_ = std::max(max_stops_, row.stops.size());
    if (row.stops.empty()) return;
    for (const auto& [field, cell] : row.stops.front()) {
      if (std::find(stop_fields_.begin(), stop_fields_.end(), field) == stop_fields_.end()) {
        stop_fields_.push_back(field);
      }
    }
  }
  std::vector<std::string> all() const {
    std::vector<std::string> columns = metric_;
    for (std::size_t k = 1; k <= max_stops_; ++k) {
      for (const std::string& f : stop_fields_)
        columns.push_back("stop" + std::to_string(k) + "_" + f);
    }
    return columns;
  }

 private:
  std::vector<std::string> metric_, stop_fields_, last_;
  std::set<std::string> seen_;
  std::size_t max_stops_ = 0;
};

}  // namespace

void writeResultsCsv(std::ostream& out, const std::vector<std::string>& swept_keys,
                     std::size_t count, const std::function<ResultRow(std::size_t)>& row) {
  MetricColumns columns;
  for (std::size_t i = 0; i < count; ++i) columns.add(row(i));
  const std::vector<std::string> metric_columns = columns.all();
  std::string line = "id,index";
  for (const std::string& k : swept_keys) addField(line, csvField(k));
  line += ",seed,status,simulated_time_s";
  for (const std::string& c : metric_columns) addField(line, c);
  out << line << "\n";
  std::map<std::string, std::string> cells;
  for (std::size_t i = 0; i < count; ++i) {
    const ResultRow r = row(i);
    cells.clear();
    for (const auto& [column, cell] : r.cells) cells[column] = cell;
    for (std::size_t k = 0; k < r.stops.size(); ++k) {
      for (const auto& [field, cell] : r.stops[k]) {
        cells["stop" + std::to_string(k + 1) + "_" + field] = cell;
      }
    }
    line = r.id + "," + std::to_string(r.index);
    for (const std::string& value : r.values) addField(line, csvField(value));
    addField(line, r.seed);
    addField(line, csvField(r.status));
    addField(line, r.simulated_time_s);
    for (const std::string& c : metric_columns) {
      auto it = cells.find(c);
      addField(line, it == cells.end() ? std::string() : it->second);
    }
    out << line << "\n";
  }
}

std::string resultsCsv(const SweepManifest& m, const std::vector<RunSummary>& summaries) {
  std::ostringstream out;
  writeResultsCsv(out, m.swept_keys, summaries.size(), [&](std::size_t i) {
    return resultRow(m.runs[i], summaries[i].text, summaries[i].path);
  });
  return out.str();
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
