// gnuplot scripts of Fig. 7 (ZMP check) and Fig. 14 (leg torques), data inline as datablocks.
#include "reports/whole_body/whole_body_plots.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "reports/gnuplot.hpp"
#include "reports/zmp_figure.hpp"

namespace pedilab {

namespace {

std::string zmp_script(std::span<const WholeBodyTarget> targets, const WholeBodyResult& result,
                       const SoleGeometry& sole, const std::string& title) {
  std::string s = gnuplot_preamble("fig7_zmp_check.png", 1200, 900);
  s += zmp_figure_begin("ID");
  for (std::size_t k = 0; k < targets.size(); ++k) {
    s += zmp_figure_row(targets[k].t, targets[k].zmp, result.dynamics.zmp.col(static_cast<Eigen::Index>(k)),
                        support_region(targets[k], sole));
  }
  s += "EOD\n";
  s += zmp_figure_panels(title, "support region", "ZMP by inverse dynamics");
  return s;
}

std::string torque_script(const RobotModel& model, const WholeBodyResult& result, StepFoot leg,
                          std::span<const double> marks, const std::string& name, const std::string& title,
                          const std::string& paper_figure) {
  const auto joints = model.leg_joints(leg);
  const auto panels = static_cast<int>(joints.size());
  const int rows = (panels + 1) / 2;
  std::string s = gnuplot_preamble(name + ".png", 1200, 300 * std::max(rows, 1) + 100);
  s += "$tau << EOD\n# t, then the torque of each joint from the trunk to the foot [N m]\n";
  for (std::size_t k = 0; k < result.joints.size(); ++k) {
    s += gnuplot_value(result.joints.t[k]);
    for (int j : joints) s += "," + gnuplot_value(result.dynamics.torques(j, static_cast<Eigen::Index>(k)));
    s += "\n";
  }
  s += "EOD\n";
  for (std::size_t m = 0; m < marks.size(); ++m) {
    s += fmt::format("set arrow {} from first {}, graph 0 to first {}, graph 1 nohead dt 3 lc rgb '#888888'\n", m + 1, marks[m], marks[m]);
  }
  s += fmt::format("set multiplot layout {},2 title '{}: {} leg joint torques (cf. {})' noenhanced\n", rows, title,
                   leg == StepFoot::Left ? "left" : "right", paper_figure);
  s += "set xlabel 't [s]'\nset ylabel 'torque [N m]'\nset key off\n";
  for (int p = 0; p < panels; ++p) {
    const RobotJoint& joint = model.joints()[static_cast<std::size_t>(joints[static_cast<std::size_t>(p)])];
    s += fmt::format("set title '{}' noenhanced\n", joint.name);
    s += fmt::format(
        "plot $tau using 1:{} with lines lw 1.5 lc rgb '#1f77b4', \\\n"
        "     {} with lines dt 2 lc rgb '#d62728', {} with lines dt 2 lc rgb '#d62728'\n",
        2 + p, joint.torque_limit.upper, joint.torque_limit.lower);
  }
  s += "unset multiplot\n";
  return s;
}

}  // namespace

void plot_zmp_check(const std::filesystem::path& folder, std::span<const WholeBodyTarget> targets,
                    const WholeBodyResult& result, const SoleGeometry& sole, const std::string& title) {
  std::filesystem::create_directories(folder);
  run_gnuplot(folder, "fig7_zmp_check", zmp_script(targets, result, sole, title));
}

void plot_leg_torques(const std::filesystem::path& folder, const RobotModel& model, const WholeBodyResult& result,
                      StepFoot leg, std::span<const double> marks, const std::string& title,
                      const std::string& figure) {
  std::filesystem::create_directories(folder);
  const std::string name = fmt::format("{}_{}_leg_torques", figure, leg == StepFoot::Left ? "left" : "right");
  // "fig14" -> "Fig. 14"
  const std::string paper_figure = figure.rfind("fig", 0) == 0 ? "Fig. " + figure.substr(3) : figure;
  run_gnuplot(folder, name, torque_script(model, result, leg, marks, name, title, paper_figure));
}

}  // namespace pedilab
