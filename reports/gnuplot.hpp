#pragma once
// Runs gnuplot headless (pngcairo) on a script, from a working folder holding the data files the
// script reads. Every plot of pedilab goes through here.

#include <cstddef>
#include <filesystem>
#include <stdexcept>
#include <string>

namespace pedilab {

class PlotError : public std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Writes `script` to <folder>/<name>.gp and runs gnuplot on it in `folder`. Throws PlotError with
// gnuplot's own message if it fails. The script should `set output '<name>.png'`.
void run_gnuplot(const std::filesystem::path& folder, const std::string& name,
                 const std::string& script);

// A gnuplot single-quoted string literal of `text` (quotes doubled).
std::string gnuplot_quoted(const std::string& text);

// A swept figure's curves (Fig. 10, Fig. 16): the palette fraction of the i-th of n curves (0 to 1;
// 0 for a single one), and a plot list written once with "{AXIS}" where each panel's column goes.
double sweep_fraction(std::size_t i, std::size_t n);
std::string with_axis(std::string plots, const std::string& axis);

// The common preamble: pngcairo terminal of the given size, grid, key placement.
std::string gnuplot_preamble(const std::string& output_png, int width = 1100, int height = 700);

}  // namespace pedilab
