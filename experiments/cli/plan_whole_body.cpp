#include "experiments/cli/plan_whole_body.hpp"

#include <memory>
#include <ostream>

#include <fmt/format.h>

#include "core/robot/robot_model.hpp"
#include "experiments/render_request/open_renderer.hpp"
#include "experiments/whole_body/whole_body_output.hpp"
#include "reports/render/snapshot_strip.hpp"

namespace pedilab {

WholeBodyPlanStep prepare_whole_body_plan(const ScenarioPlan& planned, const PlanOptions& o, const std::string& title,
                                          std::ostream& out, std::ostream& err) {
  std::shared_ptr<RobotRenderer> renderer = open_renderer(*planned.robot, o.render);  // without GL: exit 1
  return [&planned, &o, title, &out, &err, renderer](const std::filesystem::path& folder, nlohmann::json& metrics) {
    const RobotModel& robot = *planned.robot;
    const WholeBodyCheck check = run_whole_body_check(folder, planned.robot, planned.run.plans, o.plots, title,
                                                      {{}, planned.settings.ground_height});
    metrics["whole_body"] = check.metrics;
    if (!check.result.ik_ok()) {
      err << "pedilab plan: --whole-body: " << check.result.metrics.ik_failures.front().message << '\n';
      return false;
    }
    if (renderer) {
      const StripReport strip = write_snapshot_strip(*renderer, robot, postures_of(check.result.joints),
                                                     o.render.strip_every, o.render.strip);
      out << fmt::format("rendered {} snapshots every {} s into {} ({:.2f} s)\n", strip.panels, o.render.strip_every,
                         o.render.strip.string(), strip.seconds);
    }
    return true;
  };
}

}  // namespace pedilab
