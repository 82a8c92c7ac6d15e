#include "report/ReportAssets.hpp"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

namespace slungsim {
namespace {

std::string readAsset(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw ReportAssetError(path +
                           ": cannot be read (the report's web files; run scripts/setup.sh, "
                           "which runs `npm ci` in report/web)");
  }
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// Text that goes into an inline <script> or <style>: nothing in it may end the element early.
std::string inlineAsset(const std::string& path) {
  std::string text = readAsset(path);
  std::string lower = text;
  for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  for (const char* bad : {"</script", "</style", "<!--"}) {
    if (lower.find(bad) != std::string::npos) {
      throw ReportAssetError(path + ": holds \"" + bad +
                             "\", which would break the inline element it goes into");
    }
  }
  return text;
}

/// The version a package.json states; checked against the lock file's pinned one.
std::string packageVersion(const std::string& web_dir, const std::string& package,
                           const nlohmann::json& lock) {
  const std::string path = web_dir + "/node_modules/" + package + "/package.json";
  const nlohmann::json j = nlohmann::json::parse(readAsset(path), nullptr, false);
  if (j.is_discarded() || !j.contains("version") || !j["version"].is_string()) {
    throw ReportAssetError(path + ": no \"version\"");
  }
  const std::string installed = j["version"].get<std::string>();
  const std::string key = "node_modules/" + package;
  const auto& packages = lock.contains("packages") ? lock["packages"] : nlohmann::json::object();
  const std::string pinned = packages.contains(key) && packages[key].contains("version")
                                 ? packages[key]["version"].get<std::string>()
                                 : std::string("?");
  if (installed != pinned) {
    throw ReportAssetError(path + ": version " + installed + ", but " + web_dir +
                           "/package-lock.json pins " + pinned + " (run scripts/setup.sh)");
  }
  return installed;
}

}  // namespace

std::string defaultReportWebDir() {
  if (const char* dir = std::getenv("SLUNGSIM_REPORT_WEB_DIR"); dir != nullptr && *dir != '\0') {
    return dir;
  }
  return SLUNGSIM_REPORT_WEB_DIR_DEFAULT;
}

ReportAssets loadReportAssets(const std::string& web_dir) {
  ReportAssets a;
  a.web_dir = web_dir;
  a.page_template = readAsset(web_dir + "/report.html");
  a.page_js = inlineAsset(web_dir + "/report.js");
  a.replay_js = inlineAsset(web_dir + "/replay.js");
  a.sweep_js = inlineAsset(web_dir + "/sweep.js");
  a.page_css = inlineAsset(web_dir + "/report.css");
  const std::string modules = web_dir + "/node_modules/";
  a.uplot_js = inlineAsset(modules + "uplot/dist/uPlot.iife.min.js");
  a.uplot_css = inlineAsset(modules + "uplot/dist/uPlot.min.css");
  a.three_core_js = inlineAsset(modules + "three/build/three.core.js");
  a.three_module_js = inlineAsset(modules + "three/build/three.module.js");
  a.orbit_controls_js = inlineAsset(modules + "three/examples/jsm/controls/OrbitControls.js");
  const std::string lock_path = web_dir + "/package-lock.json";
  const nlohmann::json lock = nlohmann::json::parse(readAsset(lock_path), nullptr, false);
  if (lock.is_discarded()) throw ReportAssetError(lock_path + ": not JSON");
  a.uplot_version = packageVersion(web_dir, "uplot", lock);
  a.three_version = packageVersion(web_dir, "three", lock);
  return a;
}

}  // namespace slungsim
