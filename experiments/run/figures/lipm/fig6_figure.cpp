// Fig. 6: the planned COM, ZMP and feet against t per axis, and on the xy-plane.
#include <fmt/format.h>

#include "experiments/run/figures/lipm/planned_motion.hpp"

namespace pedilab {

namespace {

FigureSection draw_fig6(const FigureCase& c, const FigureContext& context) {
  plot_planned_motion(c, context, "fig6", {});
  FigureSection s;
  s.title = fmt::format("Fig. 6: the planned motion ({} on {})", c.planner, c.scenario);
  s.body.paragraph("COM, ZMP and both feet against time per axis, the desired COM goals marked; and the "
                   "xy-plane with the footprints (sole rectangles).");
  s.body.image("figures/fig6/plots/fig6_time.png", "COM, ZMP and feet against time (cf. Fig. 6)");
  s.body.image("figures/fig6/plots/fig12c_xy.png", "xy-plane (cf. Fig. 12c)");
  return s;
}

}  // namespace

FigureEntry fig6_figure() { return {"fig6", "", "lipm", draw_fig6}; }

}  // namespace pedilab
