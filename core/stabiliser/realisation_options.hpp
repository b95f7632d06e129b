#pragma once
// The force layer's options (zmp_realisation.hpp) as a stabiliser's typed options: dimensionless
// shares and bandwidths, turned into physical gains by stated rules from the robot's settings, so
// that a new robot needs none.

#include "core/planning/options.hpp"
#include "core/stabiliser/zmp_realisation.hpp"

namespace pedilab {

struct RealisationOptions {
  // The foot wrenches are low-passed at this cutoff [Hz] before any use: a sensor's noise, or in
  // simulation a heavy robot's chattering sole contacts (the humanoid's total normal force swings
  // between 150 and 700 N from one millisecond to the next around its 400 N weight).
  double wrench_filter_hz = 30.0;
  // Desired ZMP kept this share of the sole's smaller half extent inside the support's edges.
  double zmp_margin_share = 0.1;
  // Share of each ankle's torque limit a desired CoP may ask (headroom for the servos' own error).
  double ankle_limit_share = 0.8;
  // Foot damping: the bandwidth at which a loaded sole's CoP follows its desired one [Hz]. The
  // tilt rate per torque error is 2 pi f / k_ankle (k_ankle the ankle servo's stiffness): the same
  // bandwidth on every robot.
  double foot_damping_hz = 4.0;
  double tilt_return_time = 0.5;  // [s]
  double max_tilt_deg = 8.0;      // [deg]
  // Foot force difference: the feet's height difference rate per body weight of load error [m/s].
  double force_difference_rate = 0.02;
  double height_return_time = 0.5;  // [s]
  // ... at most this share of the COM height [-]
  double max_height_difference_share = 0.05;
  // COM admittance: the COM target's offset rate per metre of ZMP error, as a share of the LIPM's
  // omega (1/s): 0.35 omega is 2 /s on UT-mu2 (omega 5.8 /s), the best of 0 .. 8 /s on walk-long
  // (ZMP error RMS 9.9 mm against 13.6 without, 33.5 at 8 /s); 0: off.
  double com_admittance = 0.35;
  double com_return_time = 1.0;  // [s]
  // ... at most this share of the sole's half length.
  double max_com_offset_share = 0.5;
  // A late foot seeks the floor at this speed [m/s], at most this share of the COM height deep.
  double landing_speed = 0.05;
  double max_landing_depth_share = 0.05;
  // A foot's contact counts for the force layer once it has held this long [ms] (0: at once).
  double touchdown_dwell_ms = 0.0;
};

// Adds the keys of RealisationOptions, reached from Options by `access` (Options& -> RealisationOptions&).
template <class Options, class Access>
void add_realisation_options(OptionsSchema<Options>& schema, Access access) {
  using R = RealisationOptions;
  const auto key = [access](double R::*member) {
    return [access, member](Options& o) -> double& { return access(o).*member; };
  };
  schema.real("wrench_filter_hz", key(&R::wrench_filter_hz),
              {.lower = 0.0, .upper = 500.0, .unit = "Hz", .doc = "cutoff of the foot wrenches' low-pass (0: unfiltered)"})
      .real("zmp_margin_share", key(&R::zmp_margin_share),
              {.lower = 0.0, .upper = 0.9, .doc = "desired ZMP kept this share of the sole's smaller half extent inside the support"})
      .real("ankle_limit_share", key(&R::ankle_limit_share),
            {.lower = 0.05, .upper = 1.0, .doc = "share of each ankle's torque limit a desired CoP may ask"})
      .real("foot_damping_hz", key(&R::foot_damping_hz),
            {.lower = 0.0, .upper = 30.0, .unit = "Hz", .doc = "foot damping: CoP tracking bandwidth of a loaded sole (0: off)"})
      .real("tilt_return_time", key(&R::tilt_return_time),
            {.lower = 0.01, .upper = 10.0, .unit = "s", .doc = "foot damping: time constant pulling a sole's tilt back to level"})
      .real("max_tilt_deg", key(&R::max_tilt_deg), {.lower = 0.0, .upper = 20.0, .unit = "deg", .doc = "largest sole tilt"})
      .real("force_difference_rate", key(&R::force_difference_rate),
            {.lower = 0.0, .upper = 0.5, .unit = "m/s", .doc = "foot force difference: height rate per body weight of load error (0: off)"})
      .real("height_return_time", key(&R::height_return_time),
            {.lower = 0.01, .upper = 10.0, .unit = "s", .doc = "time constant pulling sole heights back to the plan's"})
      .real("max_height_difference_share", key(&R::max_height_difference_share),
            {.lower = 0.0, .upper = 0.3, .doc = "largest foot height difference, share of the COM height"})
      .real("com_admittance", key(&R::com_admittance),
            {.lower = 0.0, .upper = 5.0, .doc = "COM admittance: COM offset rate per ZMP error, share of omega (0: off)"})
      .real("com_return_time", key(&R::com_return_time),
            {.lower = 0.01, .upper = 10.0, .unit = "s", .doc = "COM admittance: time constant pulling the offset back"})
      .real("max_com_offset_share", key(&R::max_com_offset_share),
            {.lower = 0.0, .upper = 2.0, .doc = "largest COM offset, share of the sole's half length"})
      .real("landing_speed", key(&R::landing_speed),
            {.lower = 0.0, .upper = 1.0, .unit = "m/s", .doc = "a foot the plan has landed but the sensor has not descends at this speed"})
      .real("max_landing_depth_share", key(&R::max_landing_depth_share),
            {.lower = 0.0, .upper = 0.3, .doc = "deepest landing search, share of the COM height"})
      .real("touchdown_dwell_ms", key(&R::touchdown_dwell_ms),
            {.lower = 0.0, .upper = 50.0, .unit = "ms", .doc = "a foot's contact counts once it has held this long (0: at once)"});
}

// The stated rules: margin = share x min(sole half extents); foot damping bandwidth 2 pi f;
// force difference gain = rate / (m g); COM admittance = share x omega; height and depth limits = share x COM height; COM offset
// limit = share x sole half length.
RealisationGains realisation_gains(const RealisationOptions& options, const StabiliserSettings& settings);

}  // namespace pedilab
