// Fig. 12: the COM and ZMP loci of the paper's step-variation walk, against t and on the xy-plane.
#include <fmt/format.h>

#include "experiments/run/figures/lipm/planned_motion.hpp"

namespace pedilab {

namespace {

FigureSection draw_fig12(const FigureCase& c, const FigureContext& context) {
  plot_planned_motion(c, context, "fig12", {"fig12ab_time", "Fig. 12a-b", "fig12c_xy", "Fig. 12c"});
  FigureSection s;
  s.title = fmt::format("Fig. 12: the COM and ZMP loci with varied steps ({} on {})", c.planner, c.scenario);
  s.body.paragraph("The paper's step-variation walk: the COM and ZMP (and both feet) in x and y against time, the "
                   "desired COM goals marked, and their loci on the xy-plane with the footprints.");
  s.body.image("figures/fig12/plots/fig12ab_time.png", "x and y against t (cf. Fig. 12a and 12b)");
  s.body.image("figures/fig12/plots/fig12c_xy.png", "COM and ZMP loci on the xy-plane (cf. Fig. 12c)");
  return s;
}

}  // namespace

FigureEntry fig12_figure() { return {"fig12", "", "lipm", draw_fig12}; }

}  // namespace pedilab
