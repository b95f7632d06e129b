// gnuplot scripts of a drive's ZMP and COM figures, data inline as datablocks.
#include "reports/drive/drive_plots.hpp"

#include <cmath>

#include <fmt/format.h>

#include "core/wholebody/whole_body_target.hpp"
#include "reports/gnuplot.hpp"

namespace pedilab {

namespace {

std::string value(double v) { return std::isfinite(v) ? fmt::format("{:.9g}", v) : "NaN"; }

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
  s += "$zmp << EOD\n# t, planned x, planned y, measured x, measured y, support x min, x max, y min, y max\n";
  for (const DriveSample& d : result.samples) {
    const SupportRegion region = support_region(d.planned, sole);
    Eigen::Vector2d lo = region.vertex(0), hi = lo;
    for (int v = 1; v < region.vertex_count(); ++v) {
      lo = lo.cwiseMin(region.vertex(v));
      hi = hi.cwiseMax(region.vertex(v));
    }
    const double nan = std::nan("");
    s += fmt::format("{},{},{},{},{},{},{},{},{}\n", value(d.planned.t), value(d.planned.zmp.x()), value(d.planned.zmp.y()),
                     value(d.zmp_defined ? d.zmp.x() : nan), value(d.zmp_defined ? d.zmp.y() : nan), value(lo.x()),
                     value(hi.x()), value(lo.y()), value(hi.y()));
  }
  s += "EOD\n";
  s += marks(result, pushes);
  s += fmt::format("set multiplot layout 2,1 title '{} (cf. Fig. 7)' noenhanced\n", title);
  const char* axes[2] = {"x", "y"};
  for (int a = 0; a < 2; ++a) {
    s += fmt::format("set title '{}-axis'\nset xlabel 't [s]'\nset ylabel '{} [m]'\n", axes[a], axes[a]);
    s += fmt::format(
        "plot $zmp using 1:{0}:{1} with filledcurves fc rgb '#cfe2f3' fs solid 0.8 noborder title 'planned support region', \\\n"
        "     $zmp using 1:{2} with lines lw 2 lc rgb '#d62728' title 'planned ZMP', \\\n"
        "     $zmp using 1:{3} with lines lw 1.2 lc rgb 'black' title 'measured ZMP (contact forces)'\n",
        6 + 2 * a, 7 + 2 * a, 2 + a, 4 + a);
  }
  s += "unset multiplot\n";
  return s;
}

std::string com_script(const DriveResult& result, std::span<const Push> pushes, const std::string& title) {
  std::string s = gnuplot_preamble("drive_com.png", 1200, 1000);
  s += "$com << EOD\n# t, planned x, y, z, measured x, y, z\n";
  for (const DriveSample& d : result.samples) {
    s += fmt::format("{},{},{},{},{},{},{}\n", value(d.planned.t), value(d.planned.com.x()), value(d.planned.com.y()),
                     value(d.planned.com.z()), value(d.com.position.x()), value(d.com.position.y()),
                     value(d.com.position.z()));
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
