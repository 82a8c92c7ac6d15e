// experiment.json and manifest.csv of a sweep folder (SweepResults.hpp), written run by run from
// the run list so that they cost no memory per run.

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "engine/OutputFiles.hpp"
#include "studies/SweepResults.hpp"
#include "worlds/ScenarioError.hpp"

namespace slungsim {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

/// Appends ",field" (GCC 12 warns falsely, -Wrestrict, about `out += "," + string`).
void addField(std::string& out, const std::string& field) {
  out += ',';
  out += field;
}

}  // namespace

SweepManifest makeManifest(const Experiment& e, const std::vector<SweepRun>& runs) {
  SweepManifest m;
  m.name = e.name;
  m.source = e.source_path;
  m.base = e.base;
  m.hash = experimentHash(e, runs);
  m.swept_keys = e.sweptKeys();
  m.has_seeds = !e.seeds.empty();
  m.run_count = runs.size();
  m.runs = runs;
  return m;
}

SweepManifest manifestHeader(const RunList& list, const std::string& hash, SweepOutput output) {
  const Experiment& e = list.experiment();
  SweepManifest m;
  m.name = e.name;
  m.source = e.source_path;
  m.base = e.base;
  m.hash = hash;
  m.swept_keys = e.sweptKeys();
  m.has_seeds = !e.seeds.empty();
  m.output = output;
  m.run_count = list.size();
  return m;
}

namespace {

Json runJson(const SweepRun& r) {
  Json values = Json::array();
  for (const auto& [key, value] : r.values) values.push_back(value);
  return {{"id", r.id}, {"index", r.index}, {"values", values}, {"seed", r.seed}};
}

/// experiment.json without its run list; `runs` is where the list goes (a runs folder's).
Json manifestHead(const SweepManifest& m, const Json& runs) {
  Json j;
  j["format"] = "slungsim-sweep-1";
  j["name"] = m.name;
  j["source"] = m.source;
  j["base"] = m.base;
  j["hash"] = m.hash;
  j["swept_keys"] = m.swept_keys;
  j["has_seeds"] = m.has_seeds;
  if (m.output == SweepOutput::Rows) {
    j["output"] = "rows";
    j["run_count"] = m.run_count;
  } else {
    j["runs"] = runs;
  }
  return j;
}

void manifestCsvHeader(std::ostream& out, const SweepManifest& m) {
  std::string line = "id,index";
  for (const std::string& k : m.swept_keys) addField(line, csvField(k));
  if (m.has_seeds) line += ",seed";
  out << line << "\n";
}

void manifestCsvRow(std::ostream& out, const SweepManifest& m, const SweepRun& r) {
  std::string line = r.id + "," + std::to_string(r.index);
  for (const auto& [key, value] : r.values) addField(line, csvField(value));
  if (m.has_seeds) addField(line, std::to_string(r.seed));
  out << line << "\n";
}

}  // namespace

std::string manifestJson(const SweepManifest& m) {
  Json runs = Json::array();
  for (const SweepRun& r : m.runs) runs.push_back(runJson(r));
  return manifestHead(m, runs).dump(1) + "\n";
}

void writeManifestJson(std::ostream& out, const SweepManifest& m, const RunList& list) {
  if (m.output == SweepOutput::Rows) {
    out << manifestJson(m);
    return;
  }
  // The head dumped around a placeholder, the runs in between as dump(1) would indent them at
  // depth 2 (every line two more spaces): the same bytes as manifestJson, without the DOM.
  // (runs is the last key: rfind finds it even if a name holds the same text)
  const std::string placeholder = "\"@@runs@@\"";
  const std::string head = manifestHead(m, "@@runs@@").dump(1) + "\n";
  const std::size_t at = head.rfind(placeholder);
  out << head.substr(0, at) << "[";
  for (std::size_t i = 0; i < list.size(); ++i) {
    std::string run = runJson(list.at(i)).dump(1);
    std::string indented = i == 0 ? "\n  " : ",\n  ";
    for (char c : run) {
      indented += c;
      if (c == '\n') indented += "  ";
    }
    out << indented;
  }
  out << (list.size() == 0 ? "]" : "\n ]") << head.substr(at + placeholder.size());
}

std::string manifestCsv(const SweepManifest& m) {
  std::ostringstream out;
  manifestCsvHeader(out, m);
  for (const SweepRun& r : m.runs) manifestCsvRow(out, m, r);
  return out.str();
}

void writeManifestCsv(std::ostream& out, const SweepManifest& m, const RunList& list) {
  manifestCsvHeader(out, m);
  for (std::size_t i = 0; i < list.size(); ++i) manifestCsvRow(out, m, list.at(i));
}

std::string writeStreamToTemporary(const std::string& path,
                                   const std::function<void(std::ostream&)>& write) {
  const std::string tmp = temporaryPathFor(path);
  std::error_code ec;
  try {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (out) write(out);
    out.flush();
    if (!out) throw std::runtime_error("cannot write " + path + ": " + std::strerror(errno));
  } catch (...) {
    fs::remove(tmp, ec);  // nothing half-written is left behind
    throw;
  }
  return tmp;
}

void writeStreamAtomically(const std::string& path,
                           const std::function<void(std::ostream&)>& write) {
  const std::string tmp = writeStreamToTemporary(path, write);
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw std::runtime_error("cannot write " + path + ": " + ec.message());
  }
}

SweepManifest readManifest(const std::string& path) {
  if (!fs::is_regular_file(path)) {
    throw ScenarioError(path, "", "not a sweep folder (no experiment.json)");
  }
  SweepManifest m;
  try {
    // Streamed from the file, each run converted as soon as it is parsed and dropped from the
    // document: no DOM of a long run list (a few hundred bytes a run) is built.
    std::ifstream in(path, std::ios::binary);
    const Json j = Json::parse(in, [&](int depth, Json::parse_event_t event, Json& r) {
      if (event != Json::parse_event_t::object_end || depth != 2) return true;
      SweepRun run;  // an element of "runs", the only objects at that depth
      run.id = r.at("id");
      run.index = r.at("index");
      run.seed = r.at("seed");
      for (const Json& v : r.at("values")) run.values.emplace_back("", v.get<std::string>());
      m.runs.push_back(std::move(run));
      return false;
    });
    if (j.at("format") != "slungsim-sweep-1") throw std::runtime_error("unknown format");
    m.name = j.at("name");
    m.source = j.at("source");
    m.base = j.at("base");
    m.hash = j.at("hash");
    m.swept_keys = j.at("swept_keys").get<std::vector<std::string>>();
    m.has_seeds = j.at("has_seeds");
    if (j.contains("output")) {
      if (j.at("output") != "rows") throw std::runtime_error("unknown output");
      m.output = SweepOutput::Rows;
      m.run_count = j.at("run_count");
      m.runs.clear();
      return m;
    }
    if (!j.contains("runs") || !j.at("runs").is_array()) throw std::runtime_error("no runs");
    for (SweepRun& run : m.runs) {
      run.has_seed = m.has_seeds;
      if (run.values.size() < m.swept_keys.size()) {
        throw std::runtime_error("run " + run.id + " has fewer values than swept keys");
      }
      run.values.resize(m.swept_keys.size());
      for (std::size_t i = 0; i < m.swept_keys.size(); ++i) run.values[i].first = m.swept_keys[i];
    }
    m.run_count = m.runs.size();
  } catch (const ScenarioError&) {
    throw;
  } catch (const std::exception& e) {
    throw ScenarioError(path, "", std::string("not a valid sweep experiment.json: ") + e.what());
  }
  return m;
}

}  // namespace slungsim
