#include "reports/plan/plan_plots.hpp"

#include <vector>

#include <fmt/format.h>

#include "reports/gnuplot.hpp"

namespace pedilab {

namespace {

std::string fig6_script(const std::string& title, const PlanFigureNames& names) {
  std::string s = gnuplot_preamble(names.time + ".png", 1200, 900);
  s += "set key autotitle columnhead\n";
  s += fmt::format("set multiplot layout 2,1 title '{} (cf. {})'\n", title, names.time_figure);
  const char* axes[2] = {"x", "y"};
  for (const char* a : axes) {
    s += fmt::format("set title '{}-axis'\nset xlabel 't [s]'\nset ylabel '{} [m]'\n", a, a);
    s += fmt::format(
        "plot '../trajectory.csv' using 't':'com_{0}' with lines lw 2 lc rgb '#1f77b4' title 'COM', \\\n"
        "     '../trajectory.csv' using 't':'zmp_{0}' with lines lw 1.5 lc rgb '#d62728' title 'ZMP', \\\n"
        "     '../trajectory.csv' using 't':'lfoot_{0}' with lines dt 2 lc rgb '#2ca02c' title 'left foot', \\\n"
        "     '../trajectory.csv' using 't':'rfoot_{0}' with lines dt 3 lc rgb '#9467bd' title 'right foot', \\\n"
        "     '../intervals.csv' using (column('t0')+column('T')):'{0}.dxGT' with points pt 6 ps 2 lc rgb 'black' title 'desired COM goal'\n",
        a);
  }
  s += "unset multiplot\n";
  return s;
}

std::string fig12c_script(const std::string& title, std::span<const IntervalPlan> plans,
                          const SoleGeometry& sole, const PlanFigureNames& names) {
  // Every foot placement of the run, turned by its heading: the initial stance and each landing.
  std::vector<SupportRegion> footprints;
  std::vector<Eigen::Vector2d> centres;
  auto add = [&](const Eigen::Vector3d& p, double yaw) {
    for (const auto& c : centres) {
      if ((c - p.head<2>()).norm() < 1e-9) return;
    }
    centres.push_back(p.head<2>());
    footprints.push_back(SupportRegion::sole(p.head<2>(), sole, yaw));
  };
  if (!plans.empty()) {
    add(plans.front().start.feet.left, plans.front().start.feet.left_yaw);
    add(plans.front().start.feet.right, plans.front().start.feet.right_yaw);
  }
  for (const IntervalPlan& plan : plans) {
    if (plan.swing.active) add(plan.swing.target, plan.swing.target_yaw);
  }
  std::string s = gnuplot_preamble(names.xy + ".png", 900, 900);
  s += fmt::format("set title '{} on the xy-plane (cf. {})'\n", title, names.xy_figure);
  s += "set key autotitle columnhead\nset size ratio -1\nset xlabel 'x [m]'\nset ylabel 'y [m]'\n";
  // gnuplot's autoscale ignores objects: frame the footprints explicitly.
  Eigen::Vector2d lo = centres.empty() ? Eigen::Vector2d::Zero() : centres.front();
  Eigen::Vector2d hi = lo;
  for (const SupportRegion& f : footprints) {
    for (int i = 0; i < f.vertex_count(); ++i) {
      lo = lo.cwiseMin(f.vertex(i));
      hi = hi.cwiseMax(f.vertex(i));
    }
  }
  constexpr double kFrame = 0.02;  // [m] around the footprints
  s += fmt::format("set xrange [{}:{}]\nset yrange [{}:{}]\n", lo.x() - kFrame, hi.x() + kFrame, lo.y() - kFrame,
                   hi.y() + kFrame);
  int id = 1;
  for (const SupportRegion& f : footprints) {
    s += fmt::format("set object {} polygon from {},{}", id++, f.vertex(0).x(), f.vertex(0).y());
    for (int i = 1; i <= f.vertex_count(); ++i) {
      const Eigen::Vector2d& v = f.vertex(i % f.vertex_count());
      s += fmt::format(" to {},{}", v.x(), v.y());
    }
    s += " fs empty border lc rgb '#555555' lw 1\n";
  }
  s += "plot '../trajectory.csv' using 'com_x':'com_y' with lines lw 2 lc rgb '#1f77b4' title 'COM', \\\n"
       "     '../trajectory.csv' using 'zmp_x':'zmp_y' with lines lw 1 lc rgb '#d62728' title 'ZMP'\n";
  return s;
}

}  // namespace

void plot_plan_figures(const std::filesystem::path& run_folder, std::span<const IntervalPlan> plans,
                       const SoleGeometry& sole, const std::string& title, const PlanFigureNames& names) {
  const auto plots = run_folder / "plots";
  std::filesystem::create_directories(plots);
  run_gnuplot(plots, names.time, fig6_script(title, names));
  run_gnuplot(plots, names.xy, fig12c_script(title, plans, sole, names));
}

}  // namespace pedilab
