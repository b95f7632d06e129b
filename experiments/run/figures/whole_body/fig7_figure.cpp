// Fig. 7: the planned ZMP against the ZMP of the full multibody motion (IK of the plan, inverse dynamics).
#include <fmt/format.h>

#include "core/metrics/margin_profile.hpp"
#include "experiments/run/figures/whole_body/checked_case.hpp"
#include "reports/whole_body/whole_body_plots.hpp"

namespace pedilab {

namespace {

FigureSection draw_fig7(const FigureCase& c, const FigureContext& context) {
  const auto folder = context.report_folder / "figures" / "fig7";
  std::filesystem::create_directories(folder);
  const CheckedCase checked = check_case(context, c.planner, context.spec->scenario_named(c.scenario));
  plot_zmp_check(folder, checked.targets, checked.result, context.settings.sole, c.scenario + " / " + c.planner);
  const WholeBodyMetrics& m = checked.result.metrics;
  FigureSection s;
  s.title = fmt::format("Fig. 7: planned ZMP against the inverse-dynamics ZMP ({} on {})", c.planner, c.scenario);
  s.body.paragraph(fmt::format(
      "The ZMP of the full multibody motion (IK of the plan, inverse dynamics) against the planned ZMP, with the "
      "support region shaded. Error max {:.1f} mm, RMS {:.1f} mm; least margin {:.1f} mm; {:.4f} s outside the "
      "support region, {:.4f} mm s of violation (the integral of the depth outside).{}",
      1e3 * m.zmp_error_max, 1e3 * m.zmp_error_rms, 1e3 * m.zmp_margin.min, m.zmp_margin.violation_time,
      kMillimetreSecondsPerMetreSecond * m.zmp_margin.violation_integral, ik_note(checked.result)));
  s.body.image("figures/fig7/fig7_zmp_check.png", "planned and inverse-dynamics ZMP (cf. Fig. 7)");
  return s;
}

}  // namespace

FigureEntry fig7_figure() { return {"fig7", "", "whole-body", draw_fig7}; }

}  // namespace pedilab
