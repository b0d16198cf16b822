#pragma once
// Figures through gnuplot (Debian's gnuplot-nox, pngcairo terminal). The PNG appears
// under its name only when gnuplot succeeded.
#include <filesystem>
#include <string>
#include <string_view>

namespace cfddem::plot {

struct PngSize {
  int width = 1100;
  int height = 800;
};

// Runs `script` (which sets no terminal or output) and writes the figure to `png`.
// Throws std::runtime_error when gnuplot cannot be run or fails.
void render_png(std::string_view script, const std::filesystem::path& png, PngSize size = {});

// The gnuplot executable: $CFDDEM_GNUPLOT if set, else the one found at configure time.
std::string gnuplot_program();

// A gnuplot string literal for `text` (single quotes doubled).
std::string gnuplot_string(std::string_view text);

}  // namespace cfddem::plot
