#pragma once
// The force layer the ZMP-based stabilisers share (dcm-tracking, com-zmp): given the desired ZMP of
// their balance law, it makes the robot's measured ZMP follow it on a position-controlled body.
// After Kajita et al., "Biped walking stabilization based on linear inverted pendulum tracking"
// (IROS 2010), with Caron, Kheddar, Tempier (ICRA 2019) for the COM admittance:
//   1. support from contact: the soles the foot sensors say are loaded (not the plan's clock), each
//      cut to the box its ankle can hold (|CoP - ankle| fz <= share x the ankle's torque limit),
//      shrunk by a margin; the desired ZMP is clamped into their hull (saturation reported);
//   2. ZMP distribution (after Kajita 2010 and Caron 2019's least ankle torque, in closed form
//      instead of Caron's QP): in double support a load share alpha places p_d's projection on
//      the segment between the two ankles and both soles' CoPs shift by p_d's offset from it, so
//      that alpha p_L + (1 - alpha) p_R = p_d (each CoP then clamped into what its ankle holds);
//   3. foot damping control (Kajita 2010): each loaded sole tilts with
//      theta' = w_f (tau_d - tau_measured) / k_ankle - theta / T_v, i.e. its CoP moves towards the
//      desired one at the bandwidth w_f on the ankle servo's stiffness k_ankle (the tilt is a rotation
//      of the sole target; the floor holds the sole flat, so the servo's torque changes instead);
//   4. foot force difference control (Kajita 2010), double support:
//      dz' = -k_f ((f_L - f_R)_d - (f_L - f_R)_measured) - dz / T_z, half to each sole;
//   5. COM admittance (Caron 2019, the ZMP compensation of Nagasaka in position form):
//      dc' = -A_c (p_d - p_measured) - dc / T_c, the COM target offset;
//   6. landing: a swing foot still in the air when the plan has landed it descends at a stated
//      speed until its sensor loads (late landing); one loaded before the plan lands it keeps the
//      height of its touchdown (early landing: no pressing into the floor) and is damped from then.
// Every state is bounded (tilt, offsets, depth) and decays back to the reference when its cause ends.

#include <array>

#include <Eigen/Core>

#include "core/geometry/support_region.hpp"
#include "core/stabiliser/stabiliser.hpp"

namespace pedilab {

// Physical gains of the force layer (from a stabiliser's options and the robot's settings).
struct RealisationGains {
  double wrench_filter = 0.0;         // first-order low-pass of the foot wrenches [rad/s]; 0: none
  double zmp_margin = 0.0;            // [m] kept from the support's edges
  double ankle_limit_share = 0.8;     // of each ankle torque limit the desired CoP may ask
  double foot_damping_bandwidth = 0.0;  // w_f [rad/s]; 0: off
  double tilt_return_time = 0.5;      // T_v [s]
  double max_tilt = 0.17;             // [rad]
  double force_difference_gain = 0.0;  // k_f [m/(N s)]; 0: off
  double height_return_time = 0.5;    // T_z [s]
  double max_height_difference = 0.02;  // [m]
  double com_admittance = 0.0;        // A_c [1/s]; 0: off
  double com_return_time = 1.0;       // T_c [s]
  double max_com_offset = 0.02;       // [m]
  double landing_speed = 0.1;         // [m/s] a late foot's descent
  double max_landing_depth = 0.02;    // [m] the most a sole's height departs from the plan's
  double touchdown_dwell = 0.0;       // [s] a foot's contact counts once it has held this long
};

// Checks the gains (std::invalid_argument naming the first bad one).
void check_realisation_gains(const RealisationGains& gains);

struct RealisationState {
  // The foot sensors as the force layer reads them: low-passed (a sole's chattering contact in
  // simulation, a sensor's noise on a robot), with their CoPs and the ZMP from them.
  std::array<Eigen::Vector3d, 2> force{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  std::array<Eigen::Vector3d, 2> torque{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  bool filtering = false;  // false until the first tick (the filter starts at the first reading)
  std::array<Eigen::Vector2d, 2> tilt{Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()};  // roll, pitch [rad]
  Eigen::Vector2d com_offset = Eigen::Vector2d::Zero();
  double height_difference = 0.0;          // left - right [m]
  std::array<double, 2> landing_offset{};  // sole height offset from the plan's [m]
  std::array<bool, 2> airborne{};          // lifted off and not yet touched down again
  std::array<double, 2> contact_held{};    // how long each foot's contact has held [s]

  void clear() { *this = RealisationState{}; }
};

// The loaded soles' hull, each sole cut to what its ankle can hold at the measured load and shrunk
// by the margin; the plan's support if no sole is loaded (the robot in the air).
SupportRegion contact_support(const StabiliserSettings& settings, const RealisationGains& gains,
                              const BalanceReference& reference, const BalanceMeasurement& measured);

// The measured CoP of one foot on the floor plane from its sensor; nullopt-like: false if unloaded.
bool foot_cop(const SensedFoot& foot, double ground_height, double min_force, Eigen::Vector2d& cop);

// Steps 1-6 for one tick: `desired_zmp` is the balance law's (unclamped); writes out (COM, feet,
// sole orientations, support, signals) from the pass-through reference already in it.
void realise_zmp(const StabiliserSettings& settings, const RealisationGains& gains, const BalanceReference& reference,
                 const BalanceMeasurement& measured, const Eigen::Vector2d& desired_zmp, RealisationState& state,
                 BalanceCommand& out);

}  // namespace pedilab
