#include "report/Report.hpp"

#include <filesystem>

#include "engine/BuildInfo.hpp"
#include "engine/OutputFiles.hpp"

namespace slungsim {
namespace fs = std::filesystem;
namespace {

/// `text` with every occurrence of `slot` replaced by `with` (no rescan of what was put in).
std::string fill(const std::string& text, const std::string& slot, const std::string& with) {
  std::string out;
  std::size_t from = 0;
  for (std::size_t at; (at = text.find(slot, from)) != std::string::npos; from = at + slot.size()) {
    out.append(text, from, at - from).append(with);
  }
  return out.append(text, from, std::string::npos);
}

/// JSON that can sit inside <script type="application/json">: '<' only occurs inside JSON
/// strings, where \u003c means the same character, so no "</script" can end the element.
std::string scriptSafeJson(const nlohmann::ordered_json& data) {
  return fill(data.dump(), "<", "\\u003c");
}

std::string htmlEscape(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '&':
        out += "&amp;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

/// A library module the page turns into a blob: URL and imports (report.js, loadThree).
std::string moduleText(const std::string& id, const std::string& text) {
  return "<script type=\"text/plain\" id=\"" + id + "\">" + text + "</script>\n";
}

nlohmann::ordered_json generator(const ReportAssets& assets, const std::string& input_dir) {
  return {{"slungsim_version", slungsimVersion()},
          {"git_revision", gitRevision()},
          {"uplot_version", assets.uplot_version},
          {"three_version", assets.three_version},
          {"input_dir", fs::absolute(input_dir).lexically_normal().string()}};
}

std::string titleOf(const nlohmann::ordered_json& data) {
  if (data["kind"] == "sweep") return "sweep " + data["experiment"]["name"].get<std::string>();
  const auto& s = data["summary"];
  return (s.contains("scenario") && s["scenario"].is_string() ? s["scenario"].get<std::string>()
                                                              : std::string("run")) +
         (s.contains("controller") && s["controller"].is_string()
              ? " (" + s["controller"].get<std::string>() + ")"
              : std::string());
}

ReportWritten writePage(const std::string& input_dir, const std::string& output_path,
                        nlohmann::ordered_json data, const ReportAssets& assets) {
  data["generator"] = generator(assets, input_dir);
  writeFileAtomically(output_path, reportPage(assets, data, titleOf(data)));
  ReportWritten w;
  w.kind = data["kind"].get<std::string>();
  w.path = output_path;
  w.bytes = fs::file_size(output_path);
  w.rows = w.kind == "run" ? data["telemetry"]["rows"].get<std::size_t>()
                           : data["results"]["rows"].size();
  return w;
}

/// runs/ID/report.html for every run of the sweep that kept its telemetry.
int writeRunReports(const std::string& sweep_dir, ReportVideo video, const ReportAssets& assets) {
  int written = 0;
  std::error_code ec;
  for (const fs::directory_entry& e : fs::directory_iterator(fs::path(sweep_dir) / "runs", ec)) {
    if (!fs::is_regular_file(e.path() / "telemetry.csv")) continue;
    const std::string page = (e.path() / "report.html").string();
    writePage(e.path().string(), page, runReportData(e.path().string(), e.path().string(), video),
              assets);
    ++written;
  }
  return written;
}

}  // namespace

std::string reportPage(const ReportAssets& assets, const nlohmann::ordered_json& data,
                       const std::string& title) {
  std::string page = assets.page_template;
  page = fill(page, "<!--slungsim:title-->", htmlEscape(title));
  page = fill(page, "<!--slungsim:style-->",
              "<style>\n" + assets.uplot_css + "\n" + assets.page_css + "\n</style>");
  const std::string modules = moduleText("lib-three-core", assets.three_core_js) +
                              moduleText("lib-three", assets.three_module_js) +
                              moduleText("lib-orbit-controls", assets.orbit_controls_js);
  const std::string scripts = "<script>\n" + assets.uplot_js + "\n</script>\n<script>\n" +
                              assets.replay_js + "\n</script>\n<script>\n" + assets.sweep_js +
                              "\n</script>\n<script>\n" + assets.page_js + "\n</script>";
  // The data first, then the libraries, then the page's scripts, which read them.
  page = fill(page, "<!--slungsim:data-->",
              "<script type=\"application/json\" id=\"report-data\">" + scriptSafeJson(data) +
                  "</script>\n" + modules + scripts);
  return page;
}

ReportWritten writeReport(const ReportRequest& request, const ReportAssets& assets) {
  const std::string& dir = request.input_dir;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    throw ReportInputError(dir + ": no such folder (a run folder or a sweep folder)");
  }
  const std::string output =
      request.output_path.empty() ? (fs::path(dir) / "report.html").string() : request.output_path;
  const std::string page_dir = fs::absolute(output).parent_path().string();
  if (isSweepFolder(dir)) {
    const int run_reports = request.run_reports ? writeRunReports(dir, request.video, assets) : 0;
    ReportWritten w = writePage(dir, output, sweepReportData(dir, page_dir), assets);
    w.run_reports = run_reports;
    return w;
  }
  if (!fs::is_regular_file(fs::path(dir) / "summary.json", ec)) {
    throw ReportInputError(dir +
                           ": neither a run folder (summary.json) nor a sweep folder "
                           "(experiment.json and results.csv)");
  }
  return writePage(dir, output, runReportData(dir, page_dir, request.video), assets);
}

}  // namespace slungsim
