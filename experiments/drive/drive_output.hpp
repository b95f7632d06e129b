#pragma once
// The files of `pedilab drive`: sim.csv (one row per control step), intervals.csv (planned against
// measured boundary states per interval), footsteps.csv (per touchdown) and the parts of
// metrics.json.
//
//   sim.csv: t, interval, holding (1 after the motion), com_x, com_y, com_z, com_vx, com_vy, com_vz
//            (measured: the true multibody COM), planned_com_x, planned_com_y, planned_com_z,
//            base_x, base_y, base_z, base_qw, base_qx, base_qy, base_qz, zmp_x, zmp_y (measured:
//            centre of pressure of the floor contacts; "nan" while the floor carries nothing),
//            planned_zmp_x, planned_zmp_y, fz_left, fz_right (floor's vertical force per sole),
//            push_x, push_y, zmp_sensed_x, zmp_sensed_y (from the ankle force/torque sensors; "nan"
//            while neither foot's sensor carries the contact threshold), fz_sensed_left,
//            fz_sensed_right (sensed vertical forces), contact_left, contact_right (1 in contact:
//            the contact detector), then tau_<joint> (applied) for every joint [s, m, m/s, N, N m]
//   footsteps.csv: one row per touchdown of a stepping interval (core/driver/landing_metrics.hpp):
//            interval, foot, planned_time (the seam), lift_off_time, measured_time,
//            timing_error_ms (measured - planned), peak_force, peak_sensed_force (the landing
//            foot's) and peak_total_force (both feet) within the impact window after the
//            touchdown [N], each also as a multiple of the weight (_bw); "nan" where the foot did
//            not lift off or land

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
// footsteps.csv, one row per touchdown: its timing and impact; `weight` = m g [N]. Then the foot
// placement as commanded and as realised (the landing of the plan at the step's boundary: the
// target after the stepping layer `stepping`, or a footstep-choosing planner's own), `moved_by` (`stepping` if it moved this one, else "none") and the layer's
// capture-point offset at the step's boundary.
Table footsteps_table(const DriveResult& result, const DriveMetrics& metrics, double weight, const std::string& stepping);
void write_footsteps_csv(const std::filesystem::path& path, const DriveResult& result, const DriveMetrics& metrics,
                         double weight, const std::string& stepping);
void write_drive_intervals_csv(const std::filesystem::path& path, const DriveResult& result);

// How the run ended and its figures (SI units, the violation integral in mm s): fell, end, fall
// {time, cause, detail}, the ZMP and COM errors, the measured ZMP's margin and violation, slip,
// torque peaks against each joint's limit, per-interval boundary errors, timing; `landings` (touchdown
// timing and impacts, bounces, the contact detector's thresholds) and `sensing` (the sensed ZMP
// against the true one, the estimator's COM, DCM and attitude against the truth).
nlohmann::json drive_metrics_json(const RobotModel& model, const DriveResult& result, const DriveMetrics& metrics);
// The few figures the playback / online comparison puts side by side (the violation among them).
nlohmann::json drive_summary_json(const DriveResult& result, const DriveMetrics& metrics);
// The simulation's settings (physics, servos, friction, contact) as used, where each came from
// (model, robot.yaml, pedilab default) and the notes on settings that are not the model's.
nlohmann::json driver_settings_json(const MujocoRobot& robot);

}  // namespace pedilab
