// pedilab.drive: `pedilab drive` without files. The scenario planned and driven on the simulated
// robot (both modes, the chosen one's samples returned: sim.csv's columns as arrays), intervals.csv
// and footsteps.csv as dicts, metrics.json as a dict.
#include <fmt/format.h>
#include <pybind11/stl.h>

#include "core/config/yaml_reader.hpp"
#include "experiments/drive/drive_output.hpp"
#include "experiments/drive/drive_run.hpp"
#include "experiments/drive/push_option.hpp"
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
      fz_sensed_right(n, 1);
  std::vector<int> interval, holding, contact;
  interval.reserve(n);
  holding.reserve(n);
  contact.reserve(2 * n);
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
  out["contact"] = adopt(std::move(contact), {static_cast<py::ssize_t>(n), 2});
  // The applied torques, a view into the drive's own matrix (kept alive by `owner`).
  out["torques"] = view_columns(r.torques.data(), r.torques.rows(), static_cast<Eigen::Index>(n), owner);
}

py::dict drive(const py::object& scenario, const std::string& planner, const std::string& mode,
               const py::object& pushes, const py::object& robot, const py::object& options,
               const std::string& estimator) {
  const std::optional<DriveMode> drive_mode = parse_drive_mode(mode);
  if (!drive_mode) throw ConfigError(fmt::format("mode: must be 'playback' or 'online', got '{}'", mode));
  DriveSettings settings;
  const std::optional<ComEstimatorKind> kind = parse_com_estimator(estimator);
  if (!kind) throw ConfigError(fmt::format("estimator: must be 'simulator' or 'kinematic', got '{}'", estimator));
  settings.estimator.kind = *kind;
  settings.pushes = pushes_argument(pushes);
  auto [loaded, source] = load_scenario_argument(scenario);
  const PlannerChoice choice = planner_choice(planner, options);
  const std::filesystem::path robot_file = path_argument(robot);
  std::optional<ScenarioPlan> planned;
  std::optional<DrivenScenario> driven;
  {
    py::gil_scoped_release release;  // a Python planner takes it back while it plans
    planned = plan_scenario(std::move(loaded), source, robot_file, choice);
    driven = drive_scenario(*planned, planner, *drive_mode, settings);
  }
  py::dict out;
  py::list joints;
  for (const RobotJoint& j : planned->robot->joints()) joints.append(j.name);
  out["joint_names"] = joints;
  out["intervals"] = table_rows(drive_intervals_table(*driven->result));
  const RobotModel& model = *planned->robot;
  out["footsteps"] = table_rows(footsteps_table(driven->metrics, model.total_mass() * model.gravity()));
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
        py::arg("estimator") = "simulator", "`pedilab drive` as arrays (see pedilab.drive)");
}

}  // namespace pedilab::python
