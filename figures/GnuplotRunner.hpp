#pragma once
// Running gnuplot for a figure, shared by every figure kind: the terminal chosen from the
// output's extension, gnuplot-safe string literals, and an atomic draw. gnuplot draws into
// FIGURE.tmp<pid>; its exit status and the completeness of what it wrote are checked (its cairo
// terminals exit 0 on a full disk with the file cut short), and only then is the temporary
// renamed to FIGURE. On every failure path the temporaries (figure, script, log) are removed.

#include <cstddef>
#include <functional>
#include <string>

namespace slungsim::gnuplot {

/// The program to run: $SLUNGSIM_GNUPLOT if set, else "gnuplot" (looked up on PATH).
std::string defaultExecutable();

/// The figures' line colours, "#rrggbb", cycling after eight.
const char* paletteColour(std::size_t index);

/// A gnuplot single-quoted string literal; throws std::invalid_argument on a line break.
std::string quoted(const std::string& text);

/// "pngcairo", "svg" or "pdfcairo" from the extension (any case); throws std::invalid_argument
/// for any other extension.
std::string terminalFor(const std::string& figure_path);

/// The `set terminal ...` line for that terminal, a white background and DejaVu Sans.
/// PDF converts the pixel size at 100 px/inch.
std::string terminalLine(const std::string& terminal, int width_px, int height_px);

/// Draws `figure_path` atomically: `script(tmp_output)` returns the gnuplot script drawing into
/// tmp_output (it is called before any file exists, so its std::invalid_argument leaves nothing
/// behind). Throws std::invalid_argument for a missing folder or unknown extension, and
/// std::runtime_error if gnuplot is missing, fails (with its own error text) or writes an
/// incomplete figure.
void draw(const std::string& executable, const std::string& figure_path,
          const std::function<std::string(const std::string& tmp_output)>& script);

}  // namespace slungsim::gnuplot
