// Writers of sim.csv and intervals.csv and the JSON of a drive's metrics.
#include "experiments/drive/drive_output.hpp"

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "core/metrics/margin_profile.hpp"
#include "experiments/output/csv_writer.hpp"
#include "experiments/output/margin_json.hpp"
#include "experiments/output/torque_peak_json.hpp"

namespace pedilab {

namespace {

nlohmann::json vector_json(const Eigen::Vector3d& v) { return nlohmann::json::array({v.x(), v.y(), v.z()}); }

nlohmann::json state_json(const ComState& s) {
  return {{"position", vector_json(s.position)}, {"velocity", vector_json(s.velocity)}};
}

// The COM error at the end of the motion: where the motion left the robot against the plan.
double final_com_error(const DriveResult& r) {
  for (auto it = r.samples.rbegin(); it != r.samples.rend(); ++it) {
    if (!it->holding) return (it->com.position - it->planned.com).norm();
  }
  return 0.0;
}

}  // namespace

void write_sim_csv(const std::filesystem::path& path, const RobotModel& model, const DriveResult& result) {
  std::vector<std::string> header{"t", "interval", "holding", "com_x", "com_y", "com_z", "com_vx", "com_vy", "com_vz",
                                  "planned_com_x", "planned_com_y", "planned_com_z", "base_x", "base_y", "base_z",
                                  "base_qw", "base_qx", "base_qy", "base_qz", "zmp_x", "zmp_y", "planned_zmp_x",
                                  "planned_zmp_y", "fz_left", "fz_right", "push_x", "push_y", "zmp_sensed_x",
                                  "zmp_sensed_y", "fz_sensed_left", "fz_sensed_right", "contact_left", "contact_right",
                                  // the stabiliser's signals (zero for an open-loop drive)
                                  "desired_zmp_x", "desired_zmp_y", "dcm_error_x", "dcm_error_y", "com_offset_x",
                                  "com_offset_y", "tilt_left_roll", "tilt_left_pitch", "tilt_right_roll",
                                  "tilt_right_pitch", "foot_height_difference", "zmp_saturated",
                                  // the stepping layer's capture-point offset at the interval's boundary
                                  "stepping_offset_x", "stepping_offset_y"};
  for (const RobotJoint& j : model.joints()) header.push_back("tau_" + j.name);
  CsvWriter csv(path, header);
  for (std::size_t k = 0; k < result.samples.size(); ++k) {
    const DriveSample& s = result.samples[k];
    csv << s.planned.t << s.interval << (s.holding ? 1 : 0);
    for (int i = 0; i < 3; ++i) csv << s.com.position(i);
    for (int i = 0; i < 3; ++i) csv << s.com.velocity(i);
    for (int i = 0; i < 3; ++i) csv << s.planned.com(i);
    for (int i = 0; i < 3; ++i) csv << s.base_position(i);
    csv << s.base_orientation.w() << s.base_orientation.x() << s.base_orientation.y() << s.base_orientation.z();
    if (s.zmp_defined) {
      csv << s.zmp.x() << s.zmp.y();
    } else {
      csv << "nan" << "nan";
    }
    csv << s.planned.zmp.x() << s.planned.zmp.y() << s.left_force << s.right_force << s.push.x() << s.push.y();
    if (s.zmp_sensed_defined) {
      csv << s.zmp_sensed.x() << s.zmp_sensed.y();
    } else {
      csv << "nan" << "nan";
    }
    csv << s.left_sensed_force << s.right_sensed_force << (s.contact[0] ? 1 : 0) << (s.contact[1] ? 1 : 0);
    const StabiliserSample& st = s.stabiliser;
    csv << st.desired_zmp.x() << st.desired_zmp.y() << st.dcm_error.x() << st.dcm_error.y() << st.com_offset.x()
        << st.com_offset.y() << st.foot_tilt[0].x() << st.foot_tilt[0].y() << st.foot_tilt[1].x() << st.foot_tilt[1].y()
        << st.foot_height_difference << (st.zmp_saturated ? 1 : 0);
    const auto k_interval = static_cast<std::size_t>(s.interval);
    const Eigen::Vector2d offset = k_interval < result.intervals.size()
                                       ? result.intervals[k_interval].stepping.capture_point_offset
                                       : Eigen::Vector2d::Zero();
    csv << offset.x() << offset.y();
    const auto tau = result.torques.col(static_cast<Eigen::Index>(k));
    for (Eigen::Index j = 0; j < tau.size(); ++j) csv << tau(j);
    csv.end_row();
  }
  csv.close();
}

namespace {

// A touchdown's figure, or "nan" where the foot never lifted off or never landed (a drive that
// ended before it): written as missing, never refused.
TableCell measured_or_nan(double value) {
  return std::isfinite(value) ? TableCell(value) : TableCell(std::string("nan"));
}

}  // namespace

Table footsteps_table(const DriveResult& result, const DriveMetrics& metrics, double weight, const std::string& stepping) {
  Table table;
  table.header = {"interval", "foot", "planned_time", "lift_off_time", "measured_time", "timing_error_ms",
                  "peak_force", "peak_force_bw", "peak_sensed_force", "peak_sensed_force_bw", "peak_total_force",
                  "peak_total_force_bw", "commanded_x", "commanded_y", "realised_x", "realised_y", "moved_by",
                  "capture_point_offset_x", "capture_point_offset_y"};
  for (const Touchdown& t : metrics.landings.touchdowns) {
    std::vector<TableCell> row{t.interval, to_string(t.foot), t.planned_time};
    for (const double v : {t.lift_off_time, t.measured_time, 1e3 * t.timing_error(), t.peak_force, t.peak_force / weight,
                           t.peak_sensed_force, t.peak_sensed_force / weight, t.peak_total_force,
                           t.peak_total_force / weight}) {
      row.push_back(measured_or_nan(v));
    }
    const auto k = static_cast<std::size_t>(t.interval);
    const IntervalRecord none;  // a touchdown always has its interval; never read past the records
    const IntervalRecord& i = k < result.intervals.size() ? result.intervals[k] : none;
    row.insert(row.end(), {i.commanded_target.x(), i.commanded_target.y(), i.realised_target.x(), i.realised_target.y(),
                           i.stepping_moved ? stepping : std::string("none"), i.stepping.capture_point_offset.x(),
                           i.stepping.capture_point_offset.y()});
    table.rows.push_back(std::move(row));
  }
  return table;
}

void write_footsteps_csv(const std::filesystem::path& path, const DriveResult& result, const DriveMetrics& metrics,
                         double weight, const std::string& stepping) {
  write_table_csv(path, footsteps_table(result, metrics, weight, stepping));
}

Table drive_intervals_table(const DriveResult& result) {
  Table table;
  table.header = {"k", "t0", "T", "foot", "finished"};
  for (const char* which : {"planned_start", "measured_start", "planned_end", "measured_end"}) {
    for (const char* q : {"x", "y", "z", "vx", "vy", "vz"}) table.header.push_back(std::string(which) + "_" + q);
  }
  for (const char* c : {"start_com_error", "end_com_error", "end_velocity_error", "zmp_error_max", "com_error_max",
                        "plan_us"}) {
    table.header.emplace_back(c);
  }
  for (const IntervalRecord& r : result.intervals) {
    if (r.T <= 0.0) continue;  // not reached
    std::vector<TableCell> row{r.index, r.start_time, r.T, to_string(r.foot), r.finished ? 1 : 0};
    for (const ComState* s : {&r.planned_start, &r.measured_start, &r.planned_end, &r.measured_end}) {
      for (int i = 0; i < 3; ++i) row.emplace_back(s->position(i));
      for (int i = 0; i < 3; ++i) row.emplace_back(s->velocity(i));
    }
    row.insert(row.end(), {(r.measured_start.position - r.planned_start.position).norm(),
                           (r.measured_end.position - r.planned_end.position).norm(),
                           (r.measured_end.velocity - r.planned_end.velocity).norm(), r.zmp_error_max,
                           r.com_error_max, r.plan_seconds * 1e6});
    table.rows.push_back(std::move(row));
  }
  return table;
}

void write_drive_intervals_csv(const std::filesystem::path& path, const DriveResult& result) {
  write_table_csv(path, drive_intervals_table(result));
}

nlohmann::json drive_summary_json(const DriveResult& r, const DriveMetrics& m) {
  nlohmann::json j = {
      {"fell", r.fell()},
      {"end", to_string(r.end)},
      {"end_time", r.end_time},
      {"fall_time", r.fall ? nlohmann::json(r.fall->time) : nlohmann::json(nullptr)},
      {"fall_cause", r.fall ? nlohmann::json(to_string(r.fall->cause)) : nlohmann::json(nullptr)},
      {"zmp_error_max", m.zmp_error_max},
      {"zmp_error_rms", m.zmp_error_rms},
      {"com_error_max", m.com_error_max},
      {"com_error_rms", m.com_error_rms},
      {"final_com_error", final_com_error(r)},
      {"foot_slip_max", m.foot_slip_max},
      {"torque_ratio_max", m.torque_ratio_max},
      {"touchdown_timing_error_max_ms", 1e3 * m.landings.timing_error_max},
      {"impact_force_max_bw", m.landings.peak_force_max},
      {"impact_total_force_max_bw", m.landings.peak_total_force_max},
      {"capture_margin_min", m.balance.capture_margin_min},
      {"capture_margin_p5", m.balance.capture_margin_p5},
      {"cop_edge_time", m.balance.cop_edge_time},
      {"trunk_yaw_end_deg", kDegreesPerRadian * m.trunk_yaw_end},
      {"planned_heading_end_deg", kDegreesPerRadian * m.planned_heading_end},
      {"heading_error_end_deg", kDegreesPerRadian * m.heading_error_end},
      {"heading_error_max_deg", kDegreesPerRadian * m.heading_error_max},
  };
  put_margin_json(j, m.zmp_margin);
  return j;
}

nlohmann::json landings_json(const DriveResult& r, const LandingMetrics& l, double weight) {
  return {{"touchdowns", l.touchdowns.size()},
          {"landed", l.landed},
          {"missed", l.missed},
          {"timing_error_mean_ms", 1e3 * l.timing_error_mean},
          {"timing_error_max_ms", 1e3 * l.timing_error_max},
          {"impact_force_max_bw", l.peak_force_max},
          {"impact_force_mean_bw", l.peak_force_mean},
          {"impact_sensed_force_max_bw", l.peak_sensed_force_max},
          {"impact_total_force_max_bw", l.peak_total_force_max},
          {"impact_total_force_mean_bw", l.peak_total_force_mean},
          {"impact_window_s", kImpactWindow},
          {"lift_off_retouches", l.lift_off_retouches},
          {"bounces", l.bounces},
          {"bounce_time_s", l.bounce_time},
          {"bounce_max_s", l.bounce_max},
          {"contact_detector",
           {{"on_threshold_n", r.contact.on_share * weight},
            {"off_threshold_n", r.contact.off_share * weight},
            {"touchdown_dwell_s", r.contact.touchdown_dwell},
            {"lift_off_dwell_s", r.contact.lift_off_dwell}}}};
}

// The task error against the commanded motion (core/driver/task_metrics.hpp); null where not measured.
nlohmann::json task_json(const TaskMetrics& t) {
  const auto number = [](double v) { return std::isnan(v) ? nlohmann::json(nullptr) : nlohmann::json(v); };
  return {{"touchdowns", t.touchdowns},
          {"touchdown_error_max", number(t.touchdown_error_max)},
          {"touchdown_error_mean", number(t.touchdown_error_mean)},
          {"rest_error", number(t.rest_error)},
          {"time_to_rest", number(t.time_to_rest)}};
}

nlohmann::json sensing_json(const SensingMetrics& s) {
  return {{"zmp_sensed_difference_rms", s.zmp_difference_rms},
          {"zmp_sensed_difference_max", s.zmp_difference_max},
          {"zmp_sensed_undefined_time", s.zmp_sensed_undefined_time},
          {"estimated_com_error_rms", s.com_error_rms},
          {"estimated_com_error_max", s.com_error_max},
          {"estimated_dcm_error_rms", s.dcm_error_rms},
          {"estimated_dcm_error_max", s.dcm_error_max},
          {"estimated_dcm_lag", s.dcm_lag},
          {"attitude_error_rms_deg", s.attitude_error_rms * 180.0 / std::numbers::pi},
          {"attitude_error_max_deg", s.attitude_error_max * 180.0 / std::numbers::pi},
          {"tilt_error_max_deg", s.tilt_error_max * 180.0 / std::numbers::pi}};
}

// Longer than 60 lines: one JSON document, a key per line in the order metrics.json shows them.
nlohmann::json drive_metrics_json(const RobotModel& model, const DriveResult& r, const DriveMetrics& m) {
  nlohmann::json peaks = nlohmann::json::object();
  for (const DriveTorquePeak& p : m.torque_peaks) peaks[p.joint] = torque_peak_json(p);
  nlohmann::json intervals = nlohmann::json::array();
  for (const IntervalRecord& i : r.intervals) {
    if (i.T <= 0.0) continue;
    intervals.push_back({{"k", i.index},
                         {"t0", i.start_time},
                         {"T", i.T},
                         {"foot", to_string(i.foot)},
                         {"finished", i.finished},
                         {"planned_start", state_json(i.planned_start)},
                         {"measured_start", state_json(i.measured_start)},
                         {"planned_end", state_json(i.planned_end)},
                         {"measured_end", state_json(i.measured_end)},
                         {"end_com_error", (i.measured_end.position - i.planned_end.position).norm()},
                         {"end_velocity_error", (i.measured_end.velocity - i.planned_end.velocity).norm()},
                         {"zmp_error_max", i.zmp_error_max},
                         {"com_error_max", i.com_error_max}});
  }
  nlohmann::json fall = nullptr;
  if (r.fall) fall = {{"time", r.fall->time}, {"cause", to_string(r.fall->cause)}, {"detail", r.fall->detail}};
  const double simulated = static_cast<double>(r.samples.size()) * r.control_period;
  nlohmann::json j = drive_summary_json(r, m);
  j.update({
      {"robot", model.settings().file.string()},
      {"fall", fall},
      {"failure", r.failure},
      {"duration", m.duration},
      {"zmp_error_max_time", m.zmp_error_max_time},
      {"zmp_undefined_time", m.zmp_undefined_time},
      {"com_error_max_time", m.com_error_max_time},
      {"foot_slip_max_time", m.foot_slip_max_time},
      {"torque_peaks", peaks},
      {"torque_ratio_max_joint", m.torque_ratio_max_joint},
      {"torque_ratio_max_limit", m.torque_ratio_max_limit},
      {"torque_ratio_max_limit_source", m.torque_ratio_max_limit_source},
      {"self_contact_time", m.self_contact_time},
      {"landings", landings_json(r, m.landings, model.total_mass() * model.gravity())},
      {"sensing", sensing_json(m.sensing)},
      {"balance",
       {{"cop_margin_min", m.balance.cop_margin_min},
        {"cop_edge_time", m.balance.cop_edge_time},
        {"capture_margin_min", m.balance.capture_margin_min},
        {"capture_margin_min_time", m.balance.capture_margin_min_time},
        {"capture_margin_p5", m.balance.capture_margin_p5},
        {"unsupported_time", m.balance.unsupported_time}}},
      {"task", task_json(m.task)},
      {"intervals", intervals},
      {"replans",
       {{"made", r.replans},
        {"refused", r.replans_refused},
        {"first_refusal", r.replan_refusal},
        {"zmp_jump_max", r.replan_zmp_jump_max}}},
      {"ik",
       {{"trunk_yield_max_deg", r.ik_trunk_yield_max * 180.0 / std::numbers::pi},
        {"trunk_yielded_solves", r.ik_trunk_yielded_solves},
        {"near_misses", r.ik_near_misses}}},
      {"timing",
       {{"plan_s", r.timing.plan},
        {"ik_s", r.timing.ik},
        {"simulation_s", r.timing.simulation},
        {"total_s", r.timing.total},
        {"simulated_s", simulated},
        {"real_time_factor", r.timing.total > 0.0 ? simulated / r.timing.total : 0.0}}},
  });
  return j;
}

nlohmann::json driver_settings_json(const MujocoRobot& robot) {
  const MujocoRobotSettings& s = robot.settings();
  nlohmann::json gains = nlohmann::json::object();
  const auto joints = robot.model().joints();
  for (std::size_t j = 0; j < joints.size(); ++j) {
    const JointServo& servo = robot.servos()[j];
    const MotorGains* motor = s.gains_of(joints[j].name);
    // The gains before the stability reduction and the perturbation (as given, derived or the model's).
    const ServoGains given = motor ? motor->gains : ServoGains{servo.kp, servo.kd};
    gains[joints[j].name] = {{"kind", to_string(servo.kind)},
                             {"kp", servo.kp},
                             {"kd", servo.kd},
                             {"gains_source", to_string(motor ? motor->source : SettingSource::Model)},
                             {"given_kp", given.kp},
                             {"given_kd", given.kd},
                             {"torque_limit", {servo.tau_lower, servo.tau_upper}},
                             {"torque_limit_source", joints[j].torque_limit.source}};
  }
  // robot.yaml's default gains for its torque-motor joints (null: not given).
  const ServoGains* yaml = robot.model().settings().driver.servo ? &*robot.model().settings().driver.servo : nullptr;
  const auto default_gain = [&](double ServoGains::*gain) { return yaml ? nlohmann::json(yaml->*gain) : nlohmann::json(nullptr); };
  return {{"timestep", s.timestep},
          {"substeps", s.substeps},
          {"control_period", robot.control_period()},
          {"stiffness", default_gain(&ServoGains::kp)},
          {"damping", default_gain(&ServoGains::kd)},
          {"stability_share", s.stability_share},
          {"friction", s.friction},
          {"torsional_friction", s.torsional_friction},
          {"contact_time_constant", s.contact_time_constant},
          {"contact_damping_ratio", s.contact_damping_ratio},
          {"contact_threshold", robot.contact_threshold()},
          {"ground_height", robot.ground_height()},
          {"sources",
           {{"friction", to_string(s.sources.friction)},
            {"torsional_friction", to_string(s.sources.torsional_friction)},
            {"contact_time_constant", to_string(s.sources.contact)},
            {"contact_damping_ratio", to_string(s.sources.contact)},
            {"timestep", to_string(s.sources.timestep)},
            {"substeps", to_string(s.sources.substeps)}}},
          {"notes", s.notes},
          {"joint_servos", gains}};
}

}  // namespace pedilab
