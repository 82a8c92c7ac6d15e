#include "figures/GnuplotFigure.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string_view>

extern char** environ;

namespace slungsim {
namespace {

namespace fs = std::filesystem;

const char* const kColours[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e",
                                "#9467bd", "#8c564b", "#e377c2", "#17becf"};
constexpr std::size_t kColourCount = sizeof(kColours) / sizeof(kColours[0]);

/// A gnuplot single-quoted string literal ('' stands for one quote; nothing else is special).
std::string quoted(const std::string& text) {
  if (text.find('\n') != std::string::npos || text.find('\r') != std::string::npos) {
    throw std::invalid_argument("figure text or path contains a line break: " + text);
  }
  std::string out = "'";
  for (char c : text) {
    out += c;
    if (c == '\'') out += '\'';
  }
  return out + "'";
}

std::vector<std::string> csvHeader(const std::string& csv_path) {
  std::ifstream in(csv_path);
  if (!in) throw std::invalid_argument("cannot read telemetry file " + csv_path);
  std::string line;
  if (!std::getline(in, line)) {
    throw std::invalid_argument("telemetry file " + csv_path + " is empty (no header row)");
  }
  if (!line.empty() && line.back() == '\r') line.pop_back();
  std::vector<std::string> names;
  std::stringstream ss(line);
  std::string name;
  while (std::getline(ss, name, ',')) names.push_back(name);
  return names;
}

/// 1-based column number of `name` in `header`; throws naming the file and the known columns.
int columnNumber(const std::vector<std::string>& header, const std::string& name,
                 const std::string& csv_path) {
  const auto it = std::find(header.begin(), header.end(), name);
  if (it == header.end()) {
    std::string known;
    for (const std::string& h : header) known += (known.empty() ? "" : ", ") + h;
    throw std::invalid_argument("telemetry file " + csv_path + " has no column '" + name +
                                "' (columns: " + known + ")");
  }
  return static_cast<int>(it - header.begin()) + 1;
}

std::string usingClause(int t_col, int y_col, double scale) {
  std::ostringstream u;
  u << "using " << t_col << ":";
  if (scale == 1.0) {
    u << y_col;
  } else {
    u << "(column(" << y_col << ")*" << scale << ")";
  }
  return u.str();
}

std::string extensionOf(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

std::string readAll(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Whether `path` holds a whole figure of this terminal: gnuplot's cairo terminals exit 0 even
/// when the disk fills up and the file is cut short, so the ending is checked (PNG: the IEND
/// chunk; SVG: the closing tag; PDF: the %%EOF marker).
bool figureIsComplete(const std::string& path, const std::string& terminal) {
  const std::string bytes = readAll(path);
  auto endsWith = [&bytes](std::string_view tail) {
    return bytes.size() >= tail.size() &&
           std::string_view(bytes).substr(bytes.size() - tail.size()) == tail;
  };
  if (terminal == "pngcairo") {
    static constexpr char kIend[] = "\0\0\0\0IEND\xae\x42\x60\x82";
    return bytes.rfind("\x89PNG\r\n\x1a\n", 0) == 0 &&
           endsWith(std::string_view(kIend, sizeof kIend - 1));
  }
  std::string_view trimmed(bytes);
  while (!trimmed.empty() && std::isspace(static_cast<unsigned char>(trimmed.back()))) {
    trimmed.remove_suffix(1);
  }
  const std::string_view marker = terminal == "svg" ? "</svg>" : "%%EOF";
  return trimmed.size() >= marker.size() &&
         trimmed.substr(trimmed.size() - marker.size()) == marker;
}

/// A temporary file that is removed when this goes out of scope.
struct TempFile {
  std::string path;
  ~TempFile() {
    if (!path.empty()) {
      std::error_code ec;
      fs::remove(path, ec);
    }
  }
};

/// Runs `program` with stdin from `stdin_path`, stdout discarded, stderr to `stderr_path`.
/// Returns the exit status; throws std::runtime_error if it cannot be started.
int runWithStdin(const std::string& program, const std::string& stdin_path,
                 const std::string& stderr_path) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, stdin_path.c_str(), O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, stderr_path.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0600);
  std::vector<char> arg0(program.begin(), program.end());
  arg0.push_back('\0');
  char* argv[] = {arg0.data(), nullptr};
  pid_t pid = 0;
  const int rc = posix_spawnp(&pid, program.c_str(), &actions, nullptr, argv, environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) {
    throw std::runtime_error("cannot run '" + program + "' (" + std::strerror(rc) +
                             "): gnuplot is needed for figures; install it (Debian: apt-get "
                             "install gnuplot-nox) or point SLUNGSIM_GNUPLOT at it");
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) throw std::runtime_error("waitpid failed for " + program);
  }
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  return 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
}

}  // namespace

std::vector<FigurePanel> GnuplotFigure::paperPanels() {
  return {{"z", "z [m]", "z_ref"},
          {"x", "x [m]", "x_ref"},
          {"pitch", "θ [rad]", ""},
          {"alpha", "α [rad]", ""},
          {"thrust", "u [N]", ""}};
}

GnuplotFigure::GnuplotFigure(std::string title, std::vector<FigurePanel> panels)
    : title_(std::move(title)), panels_(std::move(panels)) {
  if (panels_.empty()) throw std::invalid_argument("a figure needs at least one panel");
  const char* env = std::getenv("SLUNGSIM_GNUPLOT");
  gnuplot_ = (env && *env) ? env : "gnuplot";
}

void GnuplotFigure::addRun(const std::string& csv_path, const std::string& label) {
  runs_.push_back({csv_path, label});
}

void GnuplotFigure::setSize(int width_px, int height_px) {
  if (width_px < 100 || height_px < 100) {
    throw std::invalid_argument("figure size must be at least 100x100 px");
  }
  width_px_ = width_px;
  height_px_ = height_px;
}

void GnuplotFigure::setGnuplotExecutable(std::string executable) {
  gnuplot_ = std::move(executable);
}

std::string GnuplotFigure::terminalFor(const std::string& figure_path) {
  const std::string ext = extensionOf(figure_path);
  if (ext == ".png") return "pngcairo";
  if (ext == ".svg") return "svg";
  if (ext == ".pdf") return "pdfcairo";
  throw std::invalid_argument("figure " + figure_path +
                              ": unknown extension (use .png, .svg or .pdf)");
}

std::string GnuplotFigure::script(const std::string& figure_path,
                                  const std::string& gnuplot_output_path) const {
  if (runs_.empty()) throw std::invalid_argument("a figure needs at least one run");
  const std::string terminal = terminalFor(figure_path);

  // Resolve every column before writing anything.
  struct Columns {
    int t;
    std::vector<int> value, ref;  // ref: 0 = none
  };
  std::vector<Columns> cols;
  for (const FigureRun& run : runs_) {
    const std::vector<std::string> header = csvHeader(run.csv_path);
    Columns c{columnNumber(header, "t", run.csv_path), {}, {}};
    for (const FigurePanel& p : panels_) {
      c.value.push_back(columnNumber(header, p.column, run.csv_path));
      c.ref.push_back(p.ref_column.empty() ? 0 : columnNumber(header, p.ref_column, run.csv_path));
    }
    cols.push_back(std::move(c));
  }

  std::ostringstream s;
  s << "set encoding utf8\n";
  if (terminal == "pdfcairo") {
    s << "set terminal pdfcairo size " << width_px_ / 100.0 << "in," << height_px_ / 100.0
      << "in font 'DejaVu Sans,8' noenhanced\n";
  } else if (terminal == "svg") {
    s << "set terminal svg size " << width_px_ << "," << height_px_
      << " font 'DejaVu Sans,11' noenhanced background rgb 'white'\n";
  } else {
    s << "set terminal pngcairo size " << width_px_ << "," << height_px_
      << " font 'DejaVu Sans,10' noenhanced background rgb 'white'\n";
  }
  s << "set output " << quoted(gnuplot_output_path) << "\n"
    << "set datafile separator ','\n"
    << "set grid lc rgb '#d0d0d0'\n"
    << "set lmargin 10\nset rmargin 3\n"
    << "set multiplot layout " << panels_.size() << ",1";
  if (!title_.empty()) s << " title " << quoted(title_);
  s << "\n";
  const bool single = runs_.size() == 1;
  bool reference_titled = false;
  for (std::size_t i = 0; i < panels_.size(); ++i) {
    const FigurePanel& p = panels_[i];
    s << "set ylabel " << quoted(p.ylabel) << "\n";
    s << (i + 1 == panels_.size() ? "set xlabel 't [s]'\n" : "unset xlabel\n");
    if (i == 0) {
      s << "set key outside top center horizontal\n";
    } else {
      s << "unset key\n";
    }
    s << "plot ";
    bool first_item = true;
    for (std::size_t r = 0; r < runs_.size(); ++r) {
      const std::string colour = kColours[r % kColourCount];
      const std::string file = quoted(runs_[r].csv_path);
      if (!first_item) s << ", \\\n     ";
      first_item = false;
      s << file << " " << usingClause(cols[r].t, cols[r].value[i], p.scale)
        << " skip 1 with lines lw 1.6 lc rgb '" << colour << "' title " << quoted(runs_[r].label);
      if (cols[r].ref[i] != 0) {
        s << ", \\\n     " << file << " " << usingClause(cols[r].t, cols[r].ref[i], p.scale)
          << " skip 1 with lines dt 2 lw 1.3 lc rgb '" << (single ? "#000000" : colour) << "' ";
        if (!reference_titled && i == 0) {
          s << "title 'reference (dashed)'";
          reference_titled = true;
        } else {
          s << "notitle";
        }
      }
    }
    s << "\n";
  }
  s << "unset multiplot\nset output\n";
  return s.str();
}

void GnuplotFigure::write(const std::string& figure_path) const {
  const fs::path target(figure_path);
  const fs::path folder = target.has_parent_path() ? target.parent_path() : fs::path(".");
  if (!fs::is_directory(folder)) {
    throw std::invalid_argument("figure " + figure_path + ": folder " + folder.string() +
                                " does not exist");
  }
  const std::string tmp_figure = figure_path + ".tmp" + std::to_string(::getpid());
  const std::string text = script(figure_path, tmp_figure);  // validates before any file exists

  TempFile script_file{tmp_figure + ".gp"};
  TempFile log_file{tmp_figure + ".log"};
  TempFile figure_tmp{tmp_figure};
  {
    std::ofstream out(script_file.path, std::ios::binary | std::ios::trunc);
    out << text;
    out.close();
    if (!out) throw std::runtime_error("cannot write gnuplot script " + script_file.path);
  }
  const int status = runWithStdin(gnuplot_, script_file.path, log_file.path);
  if (status != 0) {
    throw std::runtime_error("gnuplot failed (exit status " + std::to_string(status) +
                             ") drawing " + figure_path + ": " + readAll(log_file.path));
  }
  std::error_code ec;
  if (!fs::exists(tmp_figure, ec) || fs::file_size(tmp_figure, ec) == 0) {
    throw std::runtime_error("gnuplot wrote no output for " + figure_path + " (is the disk full?)" +
                             ": " + readAll(log_file.path));
  }
  if (!figureIsComplete(tmp_figure, terminalFor(figure_path))) {
    throw std::runtime_error("gnuplot wrote an incomplete figure " + tmp_figure + " for " +
                             figure_path + " (is the disk full?): " + readAll(log_file.path));
  }
  fs::rename(tmp_figure, target, ec);
  if (ec) {
    throw std::runtime_error("cannot rename " + tmp_figure + " to " + figure_path + ": " +
                             ec.message());
  }
  figure_tmp.path.clear();  // renamed: nothing left to remove
}

}  // namespace slungsim
