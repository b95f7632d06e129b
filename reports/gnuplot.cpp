#include "reports/gnuplot.hpp"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string_view>

#include <fmt/format.h>

#ifndef PEDILAB_GNUPLOT
#define PEDILAB_GNUPLOT "gnuplot"
#endif

namespace pedilab {

void run_gnuplot(const std::filesystem::path& folder, const std::string& name,
                 const std::string& script) {
  const auto script_path = folder / (name + ".gp");
  const auto log_path = folder / (name + ".gp.log");
  {
    std::ofstream out(script_path);
    out << script;
    if (!out) throw PlotError(fmt::format("{}: cannot write the plot script", script_path.string()));
  }
  const std::string command = fmt::format("cd '{}' && '{}' '{}.gp' > '{}.gp.log' 2>&1",
                                          folder.string(), PEDILAB_GNUPLOT, name, name);
  const int status = std::system(command.c_str());
  std::string log;
  {
    std::ifstream in(log_path);
    log.assign(std::istreambuf_iterator<char>(in), {});
  }
  std::filesystem::remove(log_path);
  if (status != 0) {
    throw PlotError(fmt::format("gnuplot failed on {}: {}", script_path.string(), log));
  }
}

std::string gnuplot_preamble(const std::string& output_png, int width, int height) {
  return fmt::format(
      "set terminal pngcairo size {},{} noenhanced font 'Sans,11'\n"
      "set output '{}'\n"
      "set grid\n"
      "set key outside right top\n"
      "set datafile separator ','\n",
      width, height, output_png);
}

double sweep_fraction(std::size_t i, std::size_t n) {
  return n > 1 ? static_cast<double>(i) / static_cast<double>(n - 1) : 0.0;
}

std::string with_axis(std::string plots, const std::string& axis) {
  static constexpr std::string_view kPlaceholder = "{AXIS}";
  for (std::size_t at; (at = plots.find(kPlaceholder)) != std::string::npos;) {
    plots.replace(at, kPlaceholder.size(), axis);
  }
  return plots;
}

std::string gnuplot_quoted(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

}  // namespace pedilab
