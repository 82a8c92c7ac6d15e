#include <algorithm>
#include <cmath>
#include <filesystem>
#include <optional>
#include <vector>

#include "engine/TelemetryReader.hpp"
#include "engine/TelemetrySchema.hpp"
#include "report/Base64.hpp"
#include "report/ReportData.hpp"
#include "worlds/Sha256.hpp"

namespace slungsim {
namespace fs = std::filesystem;
namespace {

/// Column `name` of a run's header as the schema describes it: the base and cable tables, a
/// chain's link<i>_x|y|z, and a team's vehicle<i>_NAME (the vehicle block per index).
nlohmann::ordered_json columnMeta(const std::string& name) {
  nlohmann::ordered_json c;
  c["name"] = name;
  std::string base = name;
  int vehicle = 0;
  if (name.rfind("vehicle", 0) == 0) {
    const std::size_t underscore = name.find('_');
    const std::string digits = name.substr(7, underscore == std::string::npos ? 0 : underscore - 7);
    if (!digits.empty() && std::all_of(digits.begin(), digits.end(), ::isdigit)) {
      vehicle = std::stoi(digits);
      base = name.substr(underscore + 1);
    }
  }
  c["vehicle"] = vehicle;
  if (const TelemetryColumnSpec* spec = findTelemetryColumn(base)) {
    c["unit"] = spec->unit;
    c["group"] = std::string(nameOf(kTelemetryGroupNames, spec->group));
    c["meaning"] = spec->meaning;
  } else if (linkColumnIndex(name) > 0) {
    c["unit"] = kLinkColumnUnit;
    c["group"] = std::string(nameOf(kTelemetryGroupNames, TelemetryGroup::Links));
    c["meaning"] = "chain link end " + std::to_string(linkColumnIndex(name));
  } else {
    c["unit"] = "";
    c["group"] = "other";
    c["meaning"] = "";
  }
  return c;
}

/// Every finite row of the telemetry, by column (t first, as in the file).
nlohmann::ordered_json telemetryData(const std::string& csv_path) {
  TelemetryReader reader(csv_path, runFactsBeside(csv_path));
  const std::vector<std::string>& header = reader.header();
  std::vector<std::vector<double>> columns(header.size());
  std::vector<double> row;
  std::optional<double> non_finite_from_s;
  std::int64_t non_finite_rows = 0;
  while (reader.next(row)) {
    if (!reader.rowFinite()) {  // a diverged run's tail: left out of the plots and the replay
      if (!non_finite_from_s) non_finite_from_s = row[0];
      ++non_finite_rows;
      continue;
    }
    for (std::size_t i = 0; i < row.size(); ++i) columns[i].push_back(row[i]);
  }
  nlohmann::ordered_json t;
  t["file"] = fs::path(csv_path).filename().string();
  t["rows"] = columns.empty() ? 0 : columns[0].size();
  t["non_finite_rows"] = non_finite_rows;
  t["non_finite_from_s"] = non_finite_from_s ? nlohmann::ordered_json(*non_finite_from_s)
                                             : nlohmann::ordered_json(nullptr);
  nlohmann::ordered_json meta = nlohmann::ordered_json::array();
  for (const std::string& name : header) meta.push_back(columnMeta(name));
  t["columns"] = std::move(meta);
  t["values"] = std::move(columns);
  return t;
}

std::optional<fs::path> videoIn(const std::string& run_dir) {
  std::vector<fs::path> videos;
  for (const fs::directory_entry& e : fs::directory_iterator(run_dir)) {
    if (e.is_regular_file() && e.path().extension() == ".mp4") videos.push_back(e.path());
  }
  if (videos.empty()) return std::nullopt;
  std::sort(videos.begin(), videos.end());
  const auto flight = std::find_if(videos.begin(), videos.end(),
                                   [](const fs::path& p) { return p.filename() == "flight.mp4"; });
  return flight != videos.end() ? *flight : videos.front();
}

nlohmann::ordered_json videoData(const std::string& run_dir, const std::string& page_dir,
                                 ReportVideo mode) {
  const std::optional<fs::path> video = mode == ReportVideo::None ? std::nullopt : videoIn(run_dir);
  if (!video) return nullptr;
  nlohmann::ordered_json v;
  v["file"] = video->filename().string();
  v["embedded"] = mode == ReportVideo::Embed;
  v["bytes"] = fs::file_size(*video);
  v["src"] = mode == ReportVideo::Embed
                 ? "data:video/mp4;base64," +
                       base64Encode(readReportInput(video->string(), "the flight video"))
                 : relativeLink(video->string(), page_dir);
  return v;
}

nlohmann::ordered_json readSummary(const std::string& path) {
  const std::string text = readReportInput(path, "the run's summary");
  nlohmann::ordered_json summary = nlohmann::ordered_json::parse(text, nullptr, false);
  if (summary.is_discarded() || !summary.is_object()) {
    throw ReportInputError(path + ": not a JSON object (a run's summary.json)");
  }
  return summary;
}

}  // namespace

void requireReportInput(const std::string& path, const std::string& what) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) {
    throw ReportInputError(path + ": no such file (" + what + ")");
  }
}

std::string readReportInput(const std::string& path, const std::string& what) {
  requireReportInput(path, what);
  try {
    return readRegularFile(path, std::size_t{1} << 32);
  } catch (const TelemetryFileError& e) {
    throw ReportInputError(e.what());
  }
}

std::string relativeLink(const std::string& target, const std::string& page_dir) {
  const fs::path from = fs::weakly_canonical(fs::absolute(page_dir));
  return fs::weakly_canonical(fs::absolute(target)).lexically_relative(from).generic_string();
}

bool isSweepFolder(const std::string& dir) {
  std::error_code ec;
  return fs::is_regular_file(fs::path(dir) / "experiment.json", ec) &&
         fs::is_regular_file(fs::path(dir) / "results.csv", ec);
}

nlohmann::ordered_json runReportData(const std::string& run_dir, const std::string& page_dir,
                                     ReportVideo video) {
  const fs::path dir(run_dir);
  nlohmann::ordered_json data;
  data["kind"] = "run";
  data["summary"] = readSummary((dir / "summary.json").string());
  const std::string yaml =
      readReportInput((dir / "scenario.yaml").string(), "the run's resolved scenario");
  data["scenario_yaml"] = yaml;
  data["scenario_sha256_of_file"] = sha256Hex(yaml);
  const std::string csv = (dir / "telemetry.csv").string();
  requireReportInput(csv, "the run's telemetry; a run keeps it unless its outputs leave it out");
  data["telemetry"] = telemetryData(csv);
  data["video"] = videoData(run_dir, page_dir, video);
  return data;
}

}  // namespace slungsim
