// gnuplot scripts of a drive's ZMP and COM figures, data inline as datablocks.
#include "reports/drive/drive_plots.hpp"

#include <cmath>

#include <fmt/format.h>

#include "core/whole_body/whole_body_target.hpp"
#include "reports/gnuplot.hpp"
#include "reports/zmp_figure.hpp"

namespace pedilab {

namespace {

// Pushes as shaded bands and the fall as a dashed line, behind every panel.
std::string marks(const DriveResult& result, std::span<const Push> pushes) {
  std::string s;
  int id = 1;
  for (const Push& p : pushes) {
    s += fmt::format("set object {} rect from first {}, graph 0 to first {}, graph 1 behind fc rgb '#fde0c5' fs solid 0.7 noborder\n",
                     id++, p.start, p.start + p.duration);
  }
  if (result.fall) {
    s += fmt::format("set arrow 1 from first {0}, graph 0 to first {0}, graph 1 nohead dt 2 lw 1.5 lc rgb '#7f0000'\n",
                     result.fall->time);
    s += fmt::format("set label 1 'fell ({})' at first {}, graph 0.95 right textcolor rgb '#7f0000'\n",
                     to_string(result.fall->cause), result.fall->time);
  }
  return s;
}

std::string zmp_script(const DriveResult& result, std::span<const Push> pushes, const SoleGeometry& sole,
                       const std::string& title) {
  std::string s = gnuplot_preamble("drive_zmp.png", 1200, 900);
  s += zmp_figure_begin("measured");
  const Eigen::Vector2d undefined = Eigen::Vector2d::Constant(std::nan(""));
  for (const DriveSample& d : result.samples) {
    s += zmp_figure_row(d.planned.t, d.planned.zmp, d.zmp_defined ? d.zmp : undefined, support_region(d.planned, sole));
  }
  s += "EOD\n";
  s += marks(result, pushes);
  s += zmp_figure_panels(title, "planned support region", "measured ZMP (contact forces)");
  return s;
}

std::string com_script(const DriveResult& result, std::span<const Push> pushes, const std::string& title) {
  std::string s = gnuplot_preamble("drive_com.png", 1200, 1000);
  s += "$com << EOD\n# t, planned x, y, z, measured x, y, z\n";
  for (const DriveSample& d : result.samples) {
    s += fmt::format("{},{},{},{},{},{},{}\n", gnuplot_value(d.planned.t), gnuplot_value(d.planned.com.x()),
                     gnuplot_value(d.planned.com.y()), gnuplot_value(d.planned.com.z()),
                     gnuplot_value(d.com.position.x()), gnuplot_value(d.com.position.y()),
                     gnuplot_value(d.com.position.z()));
  }
  s += "EOD\n";
  s += marks(result, pushes);
  s += fmt::format("set multiplot layout 3,1 title '{}: COM' noenhanced\n", title);
  const char* axes[3] = {"x", "y", "z"};
  for (int a = 0; a < 3; ++a) {
    s += fmt::format("set title 'COM {}'\nset xlabel 't [s]'\nset ylabel '{} [m]'\n", axes[a], axes[a]);
    s += fmt::format(
        "plot $com using 1:{} with lines lw 2 lc rgb '#d62728' title 'planned', \\\n"
        "     $com using 1:{} with lines lw 1.2 lc rgb 'black' title 'measured'\n",
        2 + a, 5 + a);
  }
  s += "unset multiplot\n";
  return s;
}

}  // namespace

void plot_drive_zmp(const std::filesystem::path& folder, const DriveResult& result, std::span<const Push> pushes,
                    const SoleGeometry& sole, const std::string& title) {
  std::filesystem::create_directories(folder);
  run_gnuplot(folder, "drive_zmp", zmp_script(result, pushes, sole, title));
}

void plot_drive_com(const std::filesystem::path& folder, const DriveResult& result, std::span<const Push> pushes,
                    const std::string& title) {
  std::filesystem::create_directories(folder);
  run_gnuplot(folder, "drive_com", com_script(result, pushes, title));
}

}  // namespace pedilab
