#include "figures/GnuplotRunner.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string_view>
#include <vector>

extern char** environ;

namespace slungsim::gnuplot {
namespace {

namespace fs = std::filesystem;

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

/// Runs `program SCRIPT` with stdin from SCRIPT too, stdout discarded, stderr to
/// `stderr_path`. gnuplot reads a script named on its command line (measured: 0.3 s for a 1 MB
/// script with inline data) far faster than from stdin (2.0 s, mostly system time); stdin still
/// carries it for a stand-in that reads there. Returns the exit status; throws
/// std::runtime_error if it cannot be started.
int runScript(const std::string& program, const std::string& stdin_path,
              const std::string& stderr_path) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, stdin_path.c_str(), O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, stderr_path.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0600);
  std::vector<char> arg0(program.begin(), program.end());
  arg0.push_back('\0');
  // An absolute path, so that a script name starting with '-' is never taken for an option.
  const std::string script = fs::absolute(stdin_path).string();
  std::vector<char> arg1(script.begin(), script.end());
  arg1.push_back('\0');
  char* argv[] = {arg0.data(), arg1.data(), nullptr};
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

const char* paletteColour(std::size_t index) {
  static const char* const kColours[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e",
                                         "#9467bd", "#8c564b", "#e377c2", "#17becf"};
  return kColours[index % (sizeof(kColours) / sizeof(kColours[0]))];
}

std::string defaultExecutable() {
  const char* env = std::getenv("SLUNGSIM_GNUPLOT");
  return (env && *env) ? env : "gnuplot";
}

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

std::string terminalFor(const std::string& figure_path) {
  const std::string ext = extensionOf(figure_path);
  if (ext == ".png") return "pngcairo";
  if (ext == ".svg") return "svg";
  if (ext == ".pdf") return "pdfcairo";
  throw std::invalid_argument("figure " + figure_path +
                              ": unknown extension (use .png, .svg or .pdf)");
}

std::string terminalLine(const std::string& terminal, int width_px, int height_px) {
  std::ostringstream s;
  if (terminal == "pdfcairo") {
    s << "set terminal pdfcairo size " << width_px / 100.0 << "in," << height_px / 100.0
      << "in font 'DejaVu Sans,8' noenhanced\n";
  } else if (terminal == "svg") {
    s << "set terminal svg size " << width_px << "," << height_px
      << " font 'DejaVu Sans,11' noenhanced background rgb 'white'\n";
  } else {
    s << "set terminal pngcairo size " << width_px << "," << height_px
      << " font 'DejaVu Sans,10' noenhanced background rgb 'white'\n";
  }
  return s.str();
}

void draw(const std::string& executable, const std::string& figure_path,
          const std::function<std::string(const std::string& tmp_output)>& script) {
  const fs::path target(figure_path);
  const fs::path folder = target.has_parent_path() ? target.parent_path() : fs::path(".");
  if (!fs::is_directory(folder)) {
    throw std::invalid_argument("figure " + figure_path + ": folder " + folder.string() +
                                " does not exist");
  }
  const std::string terminal = terminalFor(figure_path);
  const std::string tmp_figure = figure_path + ".tmp" + std::to_string(::getpid());
  const std::string text = script(tmp_figure);  // validates before any file exists

  TempFile script_file{tmp_figure + ".gp"};
  TempFile log_file{tmp_figure + ".log"};
  TempFile figure_tmp{tmp_figure};
  {
    std::ofstream out(script_file.path, std::ios::binary | std::ios::trunc);
    out << text;
    out.close();
    if (!out) throw std::runtime_error("cannot write gnuplot script " + script_file.path);
  }
  const int status = runScript(executable, script_file.path, log_file.path);
  if (status != 0) {
    throw std::runtime_error("gnuplot failed (exit status " + std::to_string(status) +
                             ") drawing " + figure_path + ": " + readAll(log_file.path));
  }
  std::error_code ec;
  if (!fs::exists(tmp_figure, ec) || fs::file_size(tmp_figure, ec) == 0) {
    throw std::runtime_error("gnuplot wrote no output for " + figure_path + " (is the disk full?)" +
                             ": " + readAll(log_file.path));
  }
  if (!figureIsComplete(tmp_figure, terminal)) {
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

}  // namespace slungsim::gnuplot
