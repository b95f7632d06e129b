#pragma once
// The files of `pedilab drive`: sim.csv (one row per control step), intervals.csv (planned against
// measured boundary states per interval) and the parts of metrics.json.
//
//   sim.csv: t, interval, holding (1 after the motion), com_x, com_y, com_z, com_vx, com_vy, com_vz
//            (measured: the true multibody COM), planned_com_x, planned_com_y, planned_com_z,
//            base_x, base_y, base_z, base_qw, base_qx, base_qy, base_qz, zmp_x, zmp_y (measured:
//            centre of pressure of the floor contacts; "nan" while the floor carries nothing),
//            planned_zmp_x, planned_zmp_y, fz_left, fz_right (floor's vertical force per sole),
//            push_x, push_y, then tau_<joint> (applied) for every joint [s, m, m/s, N, N m]

#include <filesystem>

#include <nlohmann/json.hpp>

#include "core/driver/drive_metrics.hpp"
#include "core/driver/drive_result.hpp"
#include "core/driver/mujoco_robot.hpp"
#include "core/robot/robot_model.hpp"
#include "experiments/output/table.hpp"

namespace pedilab {

void write_sim_csv(const std::filesystem::path& path, const RobotModel& model, const DriveResult& result);
// intervals.csv: per interval k, t0, T, foot, finished, the planned and measured start and end
// COM states, their errors, the ZMP and COM error maxima and the plan time.
Table drive_intervals_table(const DriveResult& result);
void write_drive_intervals_csv(const std::filesystem::path& path, const DriveResult& result);

// How the run ended and its figures (SI units, the violation integral in mm s): fell, end, fall
// {time, cause, detail}, the ZMP and COM errors, the measured ZMP's margin and violation, slip,
// torque peaks against each joint's limit, per-interval boundary errors, timing.
nlohmann::json drive_metrics_json(const RobotModel& model, const DriveResult& result, const DriveMetrics& metrics);
// The few figures the playback / online comparison puts side by side (the violation among them).
nlohmann::json drive_summary_json(const DriveResult& result, const DriveMetrics& metrics);
// The simulation's settings (physics, servos, friction, contact) as used, where each came from
// (model, robot.yaml, pedilab default) and the notes on settings that are not the model's.
nlohmann::json driver_settings_json(const MujocoRobot& robot);

}  // namespace pedilab
