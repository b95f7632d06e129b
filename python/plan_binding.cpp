// pedilab.plan: `pedilab plan` without files. The scenario planned by the chosen planner, sampled
// every dt (trajectory.csv's rows as arrays), intervals.csv's rows as dicts, metrics.json as a
// dict, and with whole_body the IK postures (joints.csv), the inverse-dynamics ZMP and torques.
#include <fmt/format.h>

#include "core/config/yaml_reader.hpp"
#include "experiments/output/plan_tables.hpp"
#include "experiments/plan/plan_outputs.hpp"
#include "experiments/whole_body/whole_body_output.hpp"
#include "python/bindings.hpp"
#include "python/json_convert.hpp"
#include "python/numpy_arrays.hpp"
#include "python/tables.hpp"

namespace pedilab::python {

namespace {

const char* support_name(StepFoot support) {
  return support == StepFoot::Left ? "left" : support == StepFoot::Right ? "right" : "double";
}

void add_trajectory(py::dict& out, const std::vector<TimedSample>& samples) {
  const std::size_t n = samples.size();
  RowArray t(n, 1), com(n, 3), velocity(n, 3), acceleration(n, 2), zmp(n, 2), left(n, 3), right(n, 3), margin(n, 1),
      yaw(n, 2);
  std::vector<int> interval;
  interval.reserve(n);
  py::list support;
  for (const TimedSample& s : samples) {
    const PlanSample& p = s.plan;
    t.add(s.t);
    interval.push_back(s.interval);
    com.add_vector(p.com);
    velocity.add_vector(p.com_velocity);
    acceleration.add(p.com_acceleration.x(), p.com_acceleration.y());
    zmp.add_vector(p.zmp);
    left.add_vector(p.feet.left);
    right.add_vector(p.feet.right);
    yaw.add(p.feet.left_yaw, p.feet.right_yaw);
    margin.add(s.zmp_margin);
    support.append(support_name(p.support));
  }
  out["t"] = t.release();
  out["interval"] = adopt(std::move(interval), {static_cast<py::ssize_t>(n)});
  out["com"] = com.release();
  out["com_velocity"] = velocity.release();
  out["com_acceleration"] = acceleration.release();
  out["zmp"] = zmp.release();
  out["left_foot"] = left.release();
  out["right_foot"] = right.release();
  out["foot_yaw"] = yaw.release();
  out["zmp_margin"] = margin.release();
  out["support"] = support;
}

// joints.csv's columns: the base pose, then every joint in MJCF order. The postures are moved
// over as they are when qpos already has that order (UT-mu2), else reordered once.
py::array_t<double> postures(const RobotModel& model, JointTrajectory& joints) {
  const int base = model.base_qpos();
  const auto n = static_cast<Eigen::Index>(joints.size());
  bool in_order = base == 0 && joints.qpos.rows() == static_cast<Eigen::Index>(7 + model.joints().size());
  for (std::size_t i = 0; i < model.joints().size(); ++i) in_order = in_order && model.joints()[i].qpos == 7 + static_cast<int>(i);
  if (in_order) return adopt_columns(std::move(joints.qpos), n);
  RowArray q(joints.size(), 7 + model.joints().size());
  for (Eigen::Index k = 0; k < n; ++k) {
    for (int i = 0; i < 7; ++i) q.add(joints.qpos(base + i, k));
    for (const RobotJoint& j : model.joints()) q.add(joints.qpos(j.qpos, k));
  }
  return q.release();
}

void add_whole_body(py::dict& out, const RobotModel& model, WholeBodyCheck& check) {
  WholeBodyResult& r = check.result;
  const auto n = static_cast<Eigen::Index>(r.joints.size());
  py::list names, columns;
  for (const char* base : {"base_x", "base_y", "base_z", "base_qw", "base_qx", "base_qy", "base_qz"}) columns.append(base);
  for (const RobotJoint& j : model.joints()) {
    names.append(j.name);
    columns.append(j.name);
  }
  out["joint_names"] = names;
  out["q_columns"] = columns;
  out["q"] = postures(model, r.joints);
  out["whole_body_t"] = adopt(std::move(r.joints.t), {static_cast<py::ssize_t>(n)});
  const auto stretches = static_cast<py::ssize_t>(r.joints.stretch.size());
  out["stretch"] = adopt(std::move(r.joints.stretch), {stretches});
  out["dynamics_zmp"] = adopt_columns(std::move(r.dynamics.zmp), n);  // NaN where fz <= 0
  out["fz"] = adopt_vector(std::move(r.dynamics.fz));
  out["torques"] = adopt_columns(std::move(r.dynamics.torques), n);
}

py::dict plan(const py::object& scenario, const std::string& planner, double dt, bool whole_body,
              const py::object& robot, const py::object& options) {
  if (!(dt > 0.0)) throw ConfigError(fmt::format("dt: must be > 0, got {}", dt));
  auto [loaded, source] = load_scenario_argument(scenario);
  const PlannerChoice choice = planner_choice(planner, options);
  const std::filesystem::path robot_file = path_argument(robot);
  std::optional<ScenarioPlan> planned;
  std::optional<PlanOutputs> outputs;
  std::optional<WholeBodyCheck> check;
  {
    py::gil_scoped_release release;  // a Python planner takes it back while it plans
    planned = plan_scenario(std::move(loaded), source, robot_file, choice);
    outputs = plan_outputs(*planned, planner, dt);
    if (whole_body) {
      // As the CLI: an unsolved plan is never checked as if it were valid (without whole_body it
      // is returned, metrics["all_solved"] False).
      if (const std::vector<int> unsolved = planned->run.unsolved(); !unsolved.empty()) {
        throw std::runtime_error(fmt::format("unsolved: steps[{}] ({}): no whole-body check", unsolved.front(),
                                             describe_outcome(planned->run.plans[static_cast<std::size_t>(unsolved.front())].diagnostics)));
      }
      check = check_whole_body(planned->robot, planned->run.plans, {{}, planned->settings.ground_height});
    }
  }
  py::dict out;
  add_trajectory(out, outputs->samples);
  out["intervals"] = table_rows(intervals_table(planned->run));
  py::dict metrics = to_python(outputs->document);
  if (check) {
    metrics["whole_body"] = to_python(check->metrics);
    if (!check->result.ik_ok()) {
      // The plan cannot be realised by this robot: a failure, with where and why, as in the CLI.
      throw std::runtime_error("whole_body: " + check->result.metrics.ik_failures.front().message);
    }
    add_whole_body(out, *planned->robot, *check);
  }
  out["metrics"] = metrics;
  return out;
}

}  // namespace

void bind_plan(py::module_& m) {
  m.def("plan", &plan, py::arg("scenario"), py::arg("planner") = "bcr", py::arg("dt") = 0.005,
        py::arg("whole_body") = false, py::arg("robot") = py::none(), py::arg("options") = py::none(),
        "`pedilab plan` as arrays (see pedilab.plan)");
}

}  // namespace pedilab::python
