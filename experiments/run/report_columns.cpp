#include "experiments/run/report_columns.hpp"

namespace pedilab {

const std::vector<TableColumn>& comparison_columns() {
  static const std::vector<TableColumn> columns{
      {"lipm.x.com_goal_gap_max", "COM goal gap x", Aggregate::Max, 1e3, "mm"},
      {"lipm.y.com_goal_gap_max", "COM goal gap y", Aggregate::Max, 1e3, "mm"},
      {"lipm.com_goal_gap_max", "COM goal gap (horizontal)", Aggregate::Max, 1e3, "mm"},
      {"lipm.x.zmp_end_gap_step", "ZMP end gap x", Aggregate::Max, 1e3, "mm"},
      {"lipm.y.zmp_end_gap_step", "ZMP end gap y", Aggregate::Max, 1e3, "mm"},
      {"lipm.y.zmp_start_gap_step", "kick ZMP gap y", Aggregate::Max, 1e3, "mm"},
      {"lipm.zmp_margin_min", "LIPM ZMP margin", Aggregate::Min, 1e3, "mm"},
      {"lipm.zmp_violation_time", "LIPM ZMP outside", Aggregate::Max, 1.0, "s"},
      {"lipm.zmp_violation_integral", "LIPM ZMP violation", Aggregate::Max, 1.0, "mm s"},
      {"wb.zmp_error_rms", "ID ZMP error RMS", Aggregate::Max, 1e3, "mm"},
      {"wb.zmp_margin_min", "ID ZMP margin", Aggregate::Min, 1e3, "mm"},
      {"wb.zmp_violation_time", "ID ZMP outside", Aggregate::Max, 1.0, "s"},
      {"wb.zmp_violation_integral", "ID ZMP violation", Aggregate::Max, 1.0, "mm s"},
      {"wb.torque_ratio_max", "peak torque / joint limit", Aggregate::Max, 1.0, ""},
      {"drive.fell", "falls", Aggregate::Sum, 1.0, ""},
      {"drive.fall_rate", "share of trials not standing (playback)", Aggregate::Mean, 1.0, ""},
      {"drive_online.fall_rate", "share of trials not standing (online)", Aggregate::Mean, 1.0, ""},
      {"drive.touchdown_error_mean", "touchdown error (playback)", Aggregate::Mean, 1e3, "mm"},
      {"drive_online.touchdown_error_mean", "touchdown error (online)", Aggregate::Mean, 1e3, "mm"},
      {"drive.zmp_error_rms", "driven ZMP error RMS", Aggregate::Max, 1e3, "mm"},
      {"drive.zmp_violation_integral", "driven ZMP violation", Aggregate::Max, 1.0, "mm s"},
      {"drive.com_error_max", "driven COM error", Aggregate::Max, 1e3, "mm"},
      {"lipm.unsolved_intervals", "unsolved intervals", Aggregate::Sum, 1.0, ""},
      {"lipm.plan_time_median_us", "plan time per interval", Aggregate::Median, 1.0, "us"},
      {"lipm.plan_time_p99_us", "plan time p99", Aggregate::Max, 1.0, "us"},
  };
  return columns;
}

const std::vector<TableColumn>& headline_columns() {
  static const std::vector<TableColumn> columns{
      {"lipm.plan_time_median_us", "plan time per interval", Aggregate::Mean, 1.0, "us", Better::Lower},
      {"wb.zmp_violation_integral", "ID ZMP violation", Aggregate::Mean, 1.0, "mm s", Better::Lower},
      {"lipm.zmp_violation_integral", "LIPM ZMP violation", Aggregate::Mean, 1.0, "mm s", Better::Lower},
      {"wb.zmp_error_rms", "ID ZMP error RMS", Aggregate::Mean, 1e3, "mm", Better::Lower},
      {"wb.torque_ratio_max", "peak torque / joint limit", Aggregate::Max, 1.0, "", Better::Lower},
      {"lipm.unsolved_intervals", "unsolved intervals", Aggregate::Sum, 1.0, "", Better::Lower},
  };
  return columns;
}

}  // namespace pedilab
