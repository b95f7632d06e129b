#pragma once
// The files of `pedilab plan`: trajectory.csv, intervals.csv and the LIPM part of metrics.json.

#include <filesystem>
#include <span>

#include <nlohmann/json.hpp>

#include "core/metrics/plan_metrics.hpp"
#include "core/planning/trajectory_sampling.hpp"
#include "experiments/output/table.hpp"
#include "experiments/plan/plan_runner.hpp"

namespace pedilab {

// t, interval, com_x, com_y, com_z, com_vx, com_vy, zmp_x, zmp_y, lfoot_*, rfoot_*, then
// com_vz, com_ax, com_ay, support (double / left / right) and zmp_margin.
void write_trajectory_csv(const std::filesystem::path& path, std::span<const TimedSample> samples);

// One row per interval: k, t0, T, foot, omega, beta, Ts, per axis the initial state, the desired
// and planned boundary values, then status, iterations, constraint_violation,
// zmp_entered_support, detail and plan_us (wall time, the only column that varies between runs).
Table intervals_table(const PlanRun& run);
void write_intervals_csv(const std::filesystem::path& path, const PlanRun& run);

// The PlanMetrics (docs/metrics.md "Metrics"), SI units but the violation integral in mm s.
nlohmann::json plan_metrics_json(const PlanMetrics& metrics, const PlanRun& run);

}  // namespace pedilab
