// The run-folder files of the whole-body check: joints.csv re-loaded into a fresh MuJoCo model
// reproduces the planned COM of every whole-body sample within 0.1 mm, the exact column names, the
// metrics JSON and the plots; and the metrics arithmetic on a hand-made series.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <thread>

#include <fmt/format.h>

#include "core/whole_body/whole_body_metrics.hpp"
#include "experiments/output/plan_tables.hpp"
#include "experiments/robot/default_robot.hpp"
#include "experiments/whole_body/whole_body_output.hpp"
#include "tests/whole_body/walk_scenarios.hpp"

namespace pedilab {
namespace {

namespace fs = std::filesystem;

struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
  int column(const std::string& name) const {
    for (std::size_t i = 0; i < header.size(); ++i) {
      if (header[i] == name) return static_cast<int>(i);
    }
    ADD_FAILURE() << "no column " << name;
    return 0;
  }
};

Table read_csv(const fs::path& path) {
  std::ifstream in(path);
  Table t;
  std::string line, cell;
  std::getline(in, line);
  std::stringstream head(line);
  while (std::getline(head, cell, ',')) t.header.push_back(cell);
  while (std::getline(in, line)) {
    std::stringstream row(line);
    std::vector<double> values;
    while (std::getline(row, cell, ',')) values.push_back(std::strtod(cell.c_str(), nullptr));
    EXPECT_EQ(values.size(), t.header.size()) << path << ": " << line;
    t.rows.push_back(std::move(values));
  }
  return t;
}

class WholeBodyOutput : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    folder_ = fs::temp_directory_path() / ("pedilab-whole-body-" + std::to_string(::getpid()));
    fs::create_directories(folder_);
    const Scenario scenario = load_scenario(fs::path(PEDILAB_SOURCE_DIR) / "experiments/scenarios/walk-forward.yaml");
    motion_ = new test::PlannedMotion{scenario.name, scenario.initial, scenario.steps, {}};
    test::plan(*motion_);
    check_ = new WholeBodyCheck(run_whole_body_check(folder_, RobotModel::load(default_robot_settings_path()),
                                                     motion_->plans, true, "walk-forward / bcr"));
  }
  static void TearDownTestSuite() {
    delete check_;
    delete motion_;
    fs::remove_all(folder_);
  }

  static fs::path folder_;
  static test::PlannedMotion* motion_;
  static WholeBodyCheck* check_;
};

fs::path WholeBodyOutput::folder_;
test::PlannedMotion* WholeBodyOutput::motion_ = nullptr;
WholeBodyCheck* WholeBodyOutput::check_ = nullptr;

TEST_F(WholeBodyOutput, JointsCsvReloadedIntoTheMjcfReproducesThePlannedCom) {
  const Table joints = read_csv(folder_ / "joints.csv");
  const std::vector<WholeBodyTarget>& targets = check_->targets;
  ASSERT_EQ(joints.rows.size(), targets.size());
  const std::vector<std::string> base{"t",       "stretch", "base_x",  "base_y", "base_z",
                                      "base_qw", "base_qx", "base_qy", "base_qz"};
  ASSERT_GE(joints.header.size(), base.size());
  for (std::size_t i = 0; i < base.size(); ++i) EXPECT_EQ(joints.header[i], base[i]);
  EXPECT_EQ(joints.header.size(), base.size() + 20);

  // A fresh model straight from the MJCF: nothing of pedilab's robot model is used.
  std::array<char, 512> error{};
  std::unique_ptr<mjModel, void (*)(mjModel*)> m(
      mj_loadXML((fs::path(PEDILAB_SOURCE_DIR) / "models/ut-mu2/ut-mu2.xml").c_str(), nullptr, error.data(),
                 static_cast<int>(error.size())),
      mj_deleteModel);
  ASSERT_TRUE(m) << error.data();
  std::unique_ptr<mjData, void (*)(mjData*)> d(mj_makeData(m.get()), mj_deleteData);
  std::vector<int> qpos_of(joints.header.size(), -1);
  for (std::size_t c = base.size(); c < joints.header.size(); ++c) {
    const int id = mj_name2id(m.get(), mjOBJ_JOINT, joints.header[c].c_str());
    ASSERT_GE(id, 0) << joints.header[c] << " is not a joint of the MJCF";
    qpos_of[c] = m->jnt_qposadr[id];
  }
  const int root = m->jnt_qposadr[0];
  const int trunk = m->jnt_bodyid[0];
  double worst = 0.0;
  for (std::size_t r = 0; r < joints.rows.size(); ++r) {
    const auto& row = joints.rows[r];
    ASSERT_DOUBLE_EQ(row[0], targets[r].t);
    ASSERT_EQ(row[1], targets[r].stretch);
    for (int i = 0; i < 7; ++i) d->qpos[root + i] = row[static_cast<std::size_t>(2 + i)];
    for (std::size_t c = base.size(); c < row.size(); ++c) d->qpos[qpos_of[c]] = row[c];
    mj_kinematics(m.get(), d.get());
    mj_comPos(m.get(), d.get());
    const Eigen::Map<const Eigen::Vector3d> com(d->subtree_com + 3 * trunk);
    worst = std::max(worst, (com - targets[r].com).norm());
  }
  EXPECT_LT(worst, 1e-4) << "[m]";
}

TEST_F(WholeBodyOutput, DynamicsCsvHasTheColumnsAndValues) {
  const Table dyn = read_csv(folder_ / "dynamics.csv");
  const auto model = test::robot();
  ASSERT_EQ(dyn.header.size(), 5 + model->joints().size());
  EXPECT_EQ(dyn.header[0], "t");
  EXPECT_EQ(dyn.header[1], "stretch");
  EXPECT_EQ(dyn.header[2], "zmp_x");
  EXPECT_EQ(dyn.header[3], "zmp_y");
  EXPECT_EQ(dyn.header[4], "fz");
  for (std::size_t j = 0; j < model->joints().size(); ++j) {
    EXPECT_EQ(dyn.header[5 + j], "tau_" + model->joints()[j].name);
  }
  ASSERT_EQ(dyn.rows.size(), check_->result.joints.size());
  const std::size_t k = dyn.rows.size() / 2;
  const auto c = static_cast<Eigen::Index>(k);
  EXPECT_DOUBLE_EQ(dyn.rows[k][2], check_->result.dynamics.zmp(0, c));
  EXPECT_DOUBLE_EQ(dyn.rows[k][4], check_->result.dynamics.fz(c));
  EXPECT_DOUBLE_EQ(dyn.rows[k][5 + 7], check_->result.dynamics.torques(7, c));
  EXPECT_NEAR(dyn.rows[k][4], model->total_mass() * model->gravity(), 5.0) << "fz is about the weight";
  // Every seam is two rows at one time, the last of one stretch and the first of the next.
  int seams = 0;
  for (std::size_t r = 1; r < dyn.rows.size(); ++r) {
    if (dyn.rows[r][1] == dyn.rows[r - 1][1]) continue;
    EXPECT_EQ(dyn.rows[r][0], dyn.rows[r - 1][0]) << "row " << r;
    ++seams;
  }
  EXPECT_GE(seams, static_cast<int>(motion_->plans.size()) - 1);
}

TEST_F(WholeBodyOutput, MetricsJsonCarriesTheRunFigures) {
  const nlohmann::json& j = check_->metrics;
  const WholeBodyMetrics& m = check_->result.metrics;
  EXPECT_TRUE(j.at("ik").at("ok").get<bool>());
  EXPECT_EQ(j.at("ik").at("failures").get<int>(), 0);
  EXPECT_DOUBLE_EQ(j.at("zmp_error_max").get<double>(), m.zmp_error_max);
  EXPECT_DOUBLE_EQ(j.at("zmp_margin_min").get<double>(), m.zmp_margin.min);
  EXPECT_DOUBLE_EQ(j.at("zmp_margin_p5").get<double>(), m.zmp_margin.p5);
  EXPECT_DOUBLE_EQ(j.at("zmp_violation_time").get<double>(), m.zmp_margin.violation_time);
  EXPECT_DOUBLE_EQ(j.at("zmp_violation_integral").get<double>(), 1e3 * m.zmp_margin.violation_integral) << "mm s";
  EXPECT_DOUBLE_EQ(j.at("sample_period").get<double>(), kWholeBodySamplePeriod);
  EXPECT_FALSE(j.at("fz_negative").get<bool>());
  EXPECT_EQ(j.at("torque_peaks").size(), 20u);
  EXPECT_DOUBLE_EQ(j.at("torque_peaks").at("left_knee_flexion").at("limit").get<double>(), 4.8);
  EXPECT_EQ(j.at("torque_peaks").at("left_knee_flexion").at("limit_source").get<std::string>(), "ctrlrange");
  EXPECT_DOUBLE_EQ(j.at("torque_ratio_max_limit").get<double>(), 4.8);
  EXPECT_GT(j.at("torque_ratio_max").get<double>(), 0.1);
  EXPECT_LT(j.at("wrench_sharing_residual_max").get<double>(), 1e-9);
}

TEST_F(WholeBodyOutput, PlotsAreWritten) {
  for (const char* png : {"fig7_zmp_check.png", "fig14_left_leg_torques.png"}) {
    const fs::path p = folder_ / "plots" / png;
    ASSERT_TRUE(fs::exists(p)) << p;
    EXPECT_GT(fs::file_size(p), 10000u) << p;
  }
}

TEST(WholeBodyOutputFailures, UnreachableSamplesAreInTheMetricsNotHidden) {
  const auto model = test::robot();
  auto targets = test::targets_of(test::forward_walk(), 0.05);
  ASSERT_EQ(targets[10].stretch, targets[12].stretch);
  for (std::size_t k = 10; k < 13; ++k) targets[k].com.z() = 0.45;
  const WholeBodyResult run = run_whole_body(model, targets);
  EXPECT_FALSE(run.ik_ok());
  EXPECT_EQ(run.metrics.ik_failures.size(), 3u);
  const nlohmann::json j = whole_body_metrics_json(*model, run);
  EXPECT_FALSE(j.at("ik").at("ok").get<bool>());
  EXPECT_EQ(j.at("ik").at("failures").get<int>(), 3);
  const std::string first = j.at("ik").at("first_failures").at(0).get<std::string>();
  EXPECT_NE(first.find(fmt::format("t = {:.4f} s", targets[10].t)), std::string::npos) << first;
  EXPECT_NE(first.find("COM position"), std::string::npos) << first;
}

TEST(WholeBodyPipeline, ParallelRunsMatchSequentialRuns) {
  // The experiment runner checks many motions in parallel threads on one shared model.
  const auto model = test::robot();
  const std::vector<std::vector<WholeBodyTarget>> motions{test::targets_of(test::forward_walk(), 0.005),
                                                          test::targets_of(test::slow_sway(), 0.01)};
  std::vector<WholeBodyResult> sequential, parallel(motions.size());
  for (const auto& m : motions) sequential.push_back(run_whole_body(model, m));
  std::vector<std::thread> threads;
  for (std::size_t i = 0; i < motions.size(); ++i) {
    threads.emplace_back([&, i] { parallel[i] = run_whole_body(model, motions[i]); });
  }
  for (std::thread& t : threads) t.join();
  for (std::size_t i = 0; i < motions.size(); ++i) {
    EXPECT_TRUE(parallel[i].joints.qpos == sequential[i].joints.qpos);
    EXPECT_TRUE(parallel[i].dynamics.torques == sequential[i].dynamics.torques);
  }
}

TEST(WholeBodyMetrics, HandMadeSeries) {
  // Three samples 0.1 s apart in double support between soles at y = +-0.05, one stretch: the
  // middle one has its ZMP 0.01 m outside the hull's front edge and 0.02 m off the plan, the last
  // has fz < 0.
  const auto model = test::robot();
  std::vector<WholeBodyTarget> targets(3);
  for (std::size_t k = 0; k < 3; ++k) {
    targets[k].t = 0.1 * static_cast<double>(k);
    targets[k].feet.left = {0, 0.05, 0};
    targets[k].feet.right = {0, -0.05, 0};
  }
  const double edge = 0.5 * model->sole_geometry().length;
  ASSERT_LT(edge, 0.05 + 0.5 * model->sole_geometry().width) << "the front edge is the nearest one from the centre";
  DynamicsSeries d;
  d.zmp.resize(2, 3);
  d.zmp << 0.0, edge + 0.01, std::nan(""), 0.0, 0.0, std::nan("");
  targets[1].zmp = {edge - 0.01, 0.0};
  d.fz.resize(3);
  d.fz << 60.0, 70.0, -1.0;
  d.zmp_defined = {1, 1, 0};
  d.torques = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(model->joints().size()), 3);
  d.torques(3, 1) = -6.0;
  d.base_residual = Eigen::Vector3d(0, 1e-12, 0);
  WholeBodyMetrics m;
  measure_dynamics(*model, targets, d, m);
  EXPECT_NEAR(m.zmp_error_max, 0.02, 1e-12);
  EXPECT_DOUBLE_EQ(m.zmp_error_max_time, 0.1);
  EXPECT_NEAR(m.zmp_error_rms, std::sqrt(0.1 * 0.02 * 0.02 / 0.15), 1e-12);  // weights 0.05, 0.1
  EXPECT_NEAR(m.zmp_margin.min, -0.01, 1e-12);
  // The margin runs linearly from `edge` (the centre) to -0.01 over the first 0.1 s: outside for
  // the last 0.1 * 0.01 / (edge + 0.01) s of it, a triangle of depth 0.01 m; the second stretch
  // ends at the sample without a ZMP: outside, no depth.
  const double crossing = 0.1 * 0.01 / (edge + 0.01);
  EXPECT_NEAR(m.zmp_margin.violation_time, crossing + 0.1, 1e-12);
  EXPECT_NEAR(m.zmp_margin.violation_integral, 0.5 * crossing * 0.01, 1e-15);
  // 5 % of the defined 0.1 s below the p5 margin, on that line.
  EXPECT_NEAR(m.zmp_margin.p5, -0.01 + 0.05 * (edge + 0.01), 1e-9);
  EXPECT_EQ(m.fz_nonpositive_samples, 1u);
  EXPECT_TRUE(m.fz_negative());
  EXPECT_DOUBLE_EQ(m.fz_min, -1.0);
  EXPECT_DOUBLE_EQ(m.torque_peaks[3].peak, 6.0);
  EXPECT_NEAR(m.torque_ratio_max, 6.0 / 4.8, 1e-12);
  EXPECT_EQ(m.torque_ratio_max_joint, model->joints()[3].name);
  EXPECT_EQ(m.joints_over_rating, 1u);
}

TEST(WholeBodyMetrics, AJumpAtASeamTakesNoTimeAndIsMeasuredAsAJump) {
  // Two stretches meeting at t = 0.1 (the seam's two samples): the margin is -0.004 m on the
  // left limit and 0.02 m on the right one. Only the first stretch's own line counts as outside.
  const auto model = test::robot();
  std::vector<WholeBodyTarget> targets(6);
  const double times[6] = {0.0, 0.05, 0.1, 0.1, 0.15, 0.2};
  for (std::size_t k = 0; k < 6; ++k) {
    targets[k].t = times[k];
    targets[k].feet.left = {0, 0.05, 0};
    targets[k].feet.right = {0, -0.05, 0};
    targets[k].interval = targets[k].stretch = k < 3 ? 0 : 1;
  }
  const double edge = 0.5 * model->sole_geometry().length;
  DynamicsSeries d;
  d.zmp.resize(2, 6);
  d.zmp.row(0) << edge - 0.02, edge - 0.02, edge + 0.004, edge - 0.02, edge - 0.02, edge - 0.02;
  d.zmp.row(1).setZero();
  for (std::size_t k = 0; k < 6; ++k) targets[k].zmp = d.zmp.col(static_cast<Eigen::Index>(k));
  d.fz = Eigen::VectorXd::Constant(6, 60.0);
  d.zmp_defined.assign(6, 1);
  d.torques = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(model->joints().size()), 6);
  d.base_residual = Eigen::VectorXd::Zero(6);
  WholeBodyMetrics m;
  measure_dynamics(*model, targets, d, m);
  // 0.02 -> -0.004 over 0.05 s: outside for 0.05 * 0.004 / 0.024 s.
  const double outside = 0.05 * 0.004 / 0.024;
  EXPECT_NEAR(m.zmp_margin.violation_time, outside, 1e-15);
  EXPECT_NEAR(m.zmp_margin.violation_integral, 0.5 * outside * 0.004, 1e-15);
  EXPECT_NEAR(m.zmp_seam_jump_max, 0.024, 1e-15);
}

}  // namespace
}  // namespace pedilab
