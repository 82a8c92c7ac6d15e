#pragma once
// What a report page is made of besides its data: the page's own template, script and style
// (report/web/*.html|js|css, real files in the repository) and the JavaScript libraries it
// inlines, installed by scripts/setup.sh with `npm ci` into report/web/node_modules at the
// versions pinned in report/web/package-lock.json: uPlot (time series) and three.js (the 3-D
// replay, with its OrbitControls).
//
// They are read from that folder when a report is written, not compiled into the binary: 2.2 MB
// of library text as generated C++ sources would cost every build (and ccache) a multi-megabyte
// translation unit on a 2-core machine for a command that runs seconds, and a change to the page
// script shows without a rebuild. The folder is the source tree's (compiled in), or
// $SLUNGSIM_REPORT_WEB_DIR. Each file is checked to be there and to hold no "</script" or
// "<!--" (which would end or alter the inline <script> it goes into), and the libraries'
// versions are read from their package.json and must be the lock file's.

#include <stdexcept>
#include <string>

namespace slungsim {

/// A report cannot be written with what is installed (missing library files: run setup).
class ReportAssetError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ReportAssets {
  std::string web_dir;
  std::string page_template;  ///< report.html with its <!--slungsim:NAME--> slots
  std::string page_js, page_css, replay_js, sweep_js;
  std::string uplot_js, uplot_css;
  std::string three_core_js, three_module_js, orbit_controls_js;
  std::string uplot_version, three_version;  ///< from their package.json
};

/// $SLUNGSIM_REPORT_WEB_DIR if set, else the source tree's report/web.
std::string defaultReportWebDir();

/// Reads and checks every file; throws ReportAssetError naming the file (and what to run).
ReportAssets loadReportAssets(const std::string& web_dir = defaultReportWebDir());

}  // namespace slungsim
