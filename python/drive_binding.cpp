// pedilab.drive: `pedilab drive` without files. The scenario planned and driven on the simulated
// robot with a stabiliser (the robot's default unless named; both modes, the chosen one's samples
// returned: sim.csv's columns as arrays), intervals.csv and footsteps.csv as dicts, metrics.json
// as a dict.
#include <fmt/format.h>
#include <pybind11/stl.h>

#include "core/config/yaml_reader.hpp"
#include "core/driver/replan_blend.hpp"
#include "experiments/drive/drive_output.hpp"
#include "experiments/drive/drive_run.hpp"
#include "experiments/drive/push_option.hpp"
#include "experiments/run/replan_every.hpp"
#include "python/bindings.hpp"
#include "python/json_convert.hpp"
#include "python/numpy_arrays.hpp"
#include "python/tables.hpp"

namespace pedilab::python {

namespace {

// Each push a (t, fx, fy, duration) sequence, read as `--push T,FX,FY,DUR` is.
std::vector<Push> pushes_argument(const py::handle& pushes) {
  std::vector<Push> out;
  std::size_t i = 0;
  for (const auto& push : pushes) {
    const std::string key = fmt::format("pushes[{}]", i++);
    std::vector<double> values;
    try {
      values = push.cast<std::vector<double>>();
    } catch (const py::cast_error&) {
      throw ConfigError(fmt::format("{}: must be (t, fx, fy, duration), got {}", key, py::repr(push).cast<std::string>()));
    }
    std::string text;
    for (double v : values) text += fmt::format("{}{}", text.empty() ? "" : ",", v);
    try {
      out.push_back(parse_push(text));
    } catch (const std::invalid_argument& e) {
      throw ConfigError(fmt::format("{}: {}", key, e.what()));
    }
  }
  return out;
}

void add_samples(py::dict& out, const DrivenScenario& driven, const py::capsule& owner) {
  const DriveResult& r = *driven.result;
  const std::size_t n = r.samples.size();
  RowArray t(n, 1), com(n, 3), velocity(n, 3), planned_com(n, 3), base(n, 3), orientation(n, 4), zmp(n, 2),
      planned_zmp(n, 2), fz_left(n, 1), fz_right(n, 1), push(n, 2), zmp_sensed(n, 2), fz_sensed_left(n, 1),
      fz_sensed_right(n, 1), desired_zmp(n, 2), dcm_error(n, 2), com_offset(n, 2), tilt_left(n, 2), tilt_right(n, 2),
      height_difference(n, 1);
  std::vector<int> interval, holding, saturated, contact;
  saturated.reserve(n);
  contact.reserve(2 * n);
  interval.reserve(n);
  holding.reserve(n);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const DriveSample& s : r.samples) {
    t.add(s.planned.t);
    interval.push_back(s.interval);
    holding.push_back(s.holding ? 1 : 0);
    com.add_vector(s.com.position);
    velocity.add_vector(s.com.velocity);
    planned_com.add_vector(s.planned.com);
    base.add_vector(s.base_position);
    orientation.add(s.base_orientation.w(), s.base_orientation.x(), s.base_orientation.y(), s.base_orientation.z());
    if (s.zmp_defined) {
      zmp.add_vector(s.zmp);
    } else {
      zmp.add(nan, nan);  // the floor carries nothing: no ZMP
    }
    planned_zmp.add_vector(s.planned.zmp);
    fz_left.add(s.left_force);
    fz_right.add(s.right_force);
    push.add_vector(s.push);
    if (s.zmp_sensed_defined) {
      zmp_sensed.add_vector(s.zmp_sensed);
    } else {
      zmp_sensed.add(nan, nan);
    }
    fz_sensed_left.add(s.left_sensed_force);
    fz_sensed_right.add(s.right_sensed_force);
    contact.push_back(s.contact[0] ? 1 : 0);
    contact.push_back(s.contact[1] ? 1 : 0);
    const StabiliserSample& st = s.stabiliser;  // zero for an open-loop drive
    desired_zmp.add_vector(st.desired_zmp);
    dcm_error.add_vector(st.dcm_error);
    com_offset.add_vector(st.com_offset);
    tilt_left.add_vector(st.foot_tilt[0]);
    tilt_right.add_vector(st.foot_tilt[1]);
    height_difference.add(st.foot_height_difference);
    saturated.push_back(st.zmp_saturated ? 1 : 0);
  }
  out["t"] = t.release();
  out["interval"] = adopt(std::move(interval), {static_cast<py::ssize_t>(n)});
  out["holding"] = adopt(std::move(holding), {static_cast<py::ssize_t>(n)});
  out["com"] = com.release();
  out["com_velocity"] = velocity.release();
  out["planned_com"] = planned_com.release();
  out["base_position"] = base.release();
  out["base_orientation"] = orientation.release();
  out["zmp"] = zmp.release();
  out["planned_zmp"] = planned_zmp.release();
  out["fz_left"] = fz_left.release();
  out["fz_right"] = fz_right.release();
  out["push"] = push.release();
  out["zmp_sensed"] = zmp_sensed.release();
  out["fz_sensed_left"] = fz_sensed_left.release();
  out["fz_sensed_right"] = fz_sensed_right.release();
  // The stabiliser's signals, sim.csv's desired_zmp_x ... contact_right.
  out["desired_zmp"] = desired_zmp.release();
  out["dcm_error"] = dcm_error.release();
  out["com_offset"] = com_offset.release();
  out["tilt_left"] = tilt_left.release();
  out["tilt_right"] = tilt_right.release();
  out["foot_height_difference"] = height_difference.release();
  out["zmp_saturated"] = adopt(std::move(saturated), {static_cast<py::ssize_t>(n)});
  out["contact"] = adopt(std::move(contact), {static_cast<py::ssize_t>(n), 2});
  // The applied torques, a view into the drive's own matrix (kept alive by `owner`).
  out["torques"] = view_columns(r.torques.data(), r.torques.rows(), static_cast<Eigen::Index>(n), owner);
}

py::dict drive(const py::object& scenario, const std::string& planner, const std::string& mode,
               const py::object& pushes, const py::object& robot, const py::object& options,
               const std::string& estimator, const py::object& stabiliser, const py::object& stabiliser_options,
               const py::object& stepping, const py::object& stepping_options, const py::object& replan_every,
               double replan_blend) {
  const std::optional<DriveMode> drive_mode = parse_drive_mode(mode);
  if (!drive_mode) throw ConfigError(fmt::format("mode: must be 'playback' or 'online', got '{}'", mode));
  DriveSettings settings;
  const std::optional<ComEstimatorKind> kind = parse_com_estimator(estimator);
  if (!kind) throw ConfigError(fmt::format("estimator: must be 'simulator' or 'kinematic', got '{}'", estimator));
  settings.estimator.kind = *kind;
  settings.pushes = pushes_argument(pushes);
  if (!replan_every.is_none()) {
    try {  // "boundary", a rate's text, or seconds as a number
      settings.replan_every = py::isinstance<py::str>(replan_every)
                                  ? parse_replan_every(replan_every.cast<std::string>())
                                  : std::optional<double>(checked_replan_every(py::cast<double>(replan_every)));
    } catch (const std::invalid_argument& e) {
      throw ConfigError(std::string("replan_every: ") + e.what());
    }
    if (settings.replan_every && *drive_mode == DriveMode::Playback) {
      throw ConfigError("replan_every: playback drives plans made beforehand; use mode='online'");
    }
  }
  try {
    checked_replan_blend(replan_blend);
  } catch (const std::invalid_argument& e) {
    throw ConfigError(std::string("replan_blend: ") + e.what());
  }
  if (replan_blend != 0.0 && *drive_mode == DriveMode::Playback) {
    throw ConfigError("replan_blend: playback never replans; use mode='online'");
  }
  settings.replan_blend = replan_blend;
  auto [loaded, source] = load_scenario_argument(scenario);
  const PlannerChoice choice = planner_choice(planner, options);
  const StabiliserChoice stabilising = stabiliser_choice(stabiliser, stabiliser_options);
  const SteppingChoice stepping_layer = stepping_choice(stepping, stepping_options);
  const std::filesystem::path robot_file = path_argument(robot);
  std::optional<ScenarioPlan> planned;
  std::optional<DrivenScenario> driven;
  {
    py::gil_scoped_release release;  // a Python planner takes it back while it plans
    planned = plan_scenario(std::move(loaded), source, robot_file, choice);
    driven = drive_scenario(*planned, planner, *drive_mode, settings, stabilising, stepping_layer);
  }
  py::dict out;
  py::list joints;
  for (const RobotJoint& j : planned->robot->joints()) joints.append(j.name);
  out["joint_names"] = joints;
  out["intervals"] = table_rows(drive_intervals_table(*driven->result));
  const RobotModel& model = *planned->robot;
  out["footsteps"] = table_rows(footsteps_table(*driven->result, driven->metrics, model.total_mass() * model.gravity(),
                                                driven->stepping.entry->name));
  out["metrics"] = to_python(driven->document);
  // The drive (its simulator and recorded result) moves into the capsule the torque view keeps.
  auto [owner, kept] = capsule_owning(std::move(*driven));
  add_samples(out, *kept, owner);
  return out;
}

}  // namespace

void bind_drive(py::module_& m) {
  m.def("drive", &drive, py::arg("scenario"), py::arg("planner") = "bcr", py::arg("mode") = "playback",
        py::arg("pushes") = py::tuple(), py::arg("robot") = py::none(), py::arg("options") = py::none(),
        py::arg("estimator") = "simulator", py::arg("stabiliser") = py::none(),
        py::arg("stabiliser_options") = py::none(), py::arg("stepping") = py::none(),
        py::arg("stepping_options") = py::none(), py::arg("replan_every") = py::none(),
        py::arg("replan_blend") = 0.0, "`pedilab drive` as arrays (see pedilab.drive)");
}

}  // namespace pedilab::python
