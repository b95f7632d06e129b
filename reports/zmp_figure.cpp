// gnuplot text of the Fig. 7 layout.
#include "reports/zmp_figure.hpp"

#include <cmath>

#include <fmt/format.h>

namespace pedilab {

std::string gnuplot_value(double v) { return std::isfinite(v) ? fmt::format("{:.9g}", v) : "NaN"; }

std::string zmp_figure_begin(const std::string& other) {
  return fmt::format("$zmp << EOD\n# t, planned x, planned y, {0} x, {0} y, support x min, x max, y min, y max\n",
                     other);
}

std::string zmp_figure_row(double t, const Eigen::Vector2d& planned, const Eigen::Vector2d& other,
                           const SupportRegion& support) {
  Eigen::Vector2d lo = support.vertex(0), hi = lo;
  for (int v = 1; v < support.vertex_count(); ++v) {
    lo = lo.cwiseMin(support.vertex(v));
    hi = hi.cwiseMax(support.vertex(v));
  }
  return fmt::format("{},{},{},{},{},{},{},{},{}\n", gnuplot_value(t), gnuplot_value(planned.x()),
                     gnuplot_value(planned.y()), gnuplot_value(other.x()), gnuplot_value(other.y()),
                     gnuplot_value(lo.x()), gnuplot_value(hi.x()), gnuplot_value(lo.y()), gnuplot_value(hi.y()));
}

std::string zmp_figure_panels(const std::string& title, const std::string& support_label,
                              const std::string& other_label) {
  std::string s = fmt::format("set multiplot layout 2,1 title '{} (cf. Fig. 7)' noenhanced\n", title);
  const char* axes[2] = {"x", "y"};
  for (int a = 0; a < 2; ++a) {
    s += fmt::format("set title '{}-axis'\nset xlabel 't [s]'\nset ylabel '{} [m]'\n", axes[a], axes[a]);
    s += fmt::format(
        "plot $zmp using 1:{0}:{1} with filledcurves fc rgb '#cfe2f3' fs solid 0.8 noborder title '{4}', \\\n"
        "     $zmp using 1:{2} with lines lw 2 lc rgb '#d62728' title 'planned ZMP', \\\n"
        "     $zmp using 1:{3} with lines lw 1.2 lc rgb 'black' title '{5}'\n",
        6 + 2 * a, 7 + 2 * a, 2 + a, 4 + a, support_label, other_label);
  }
  s += "unset multiplot\n";
  return s;
}

}  // namespace pedilab
