// The force layer shared by the ZMP-based stabilisers: support from contact, ZMP distribution,
// foot damping, foot force difference, COM admittance, landing.
#include "core/stabiliser/zmp_realisation.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Eigen/Geometry>
#include <fmt/format.h>

namespace pedilab {

namespace {

constexpr std::array<StepFoot, 2> kFeet{StepFoot::Left, StepFoot::Right};

// The world rotation of a foot's heading (2-D).
Eigen::Matrix2d heading(double yaw) { return Eigen::Rotation2Dd(yaw).toRotationMatrix(); }

// A sole's box, cut to what its ankle can hold under the whole weight and shrunk by the margin; a
// sole whose ankle cannot hold any offset is the ankle's point (clamped into it). The box is in
// the world turned by the foot's yaw (SupportRegion::turned_box about the origin): for yaw 0 the
// world's own numbers, to the last bit.
void holdable_box(const StabiliserSettings& s, const RealisationGains& g, std::size_t f, const Eigen::Vector3d& sole,
                  double yaw, Eigen::Vector2d& lower, Eigen::Vector2d& upper) {
  const Eigen::Vector2d half(0.5 * s.sole.length - g.zmp_margin, 0.5 * s.sole.width - g.zmp_margin);
  const Eigen::Vector2d centre = heading(yaw).transpose() * sole.head<2>();
  const Eigen::Vector2d ankle = centre + s.ankle_from_sole[f].head<2>();
  // The ankle's reach: pitch torque moves the CoP along the foot's x, roll torque along its y.
  const Eigen::Vector2d reach(g.ankle_limit_share * s.ankle_limits[f].pitch / s.weight(),
                              g.ankle_limit_share * s.ankle_limits[f].roll / s.weight());
  for (int a = 0; a < 2; ++a) {
    const double lo = centre(a) - std::max(half(a), 0.0);
    const double hi = centre(a) + std::max(half(a), 0.0);
    lower(a) = std::clamp(ankle(a) - reach(a), lo, hi);
    upper(a) = std::clamp(ankle(a) + reach(a), lo, hi);
  }
}

Eigen::Quaterniond tilt_rotation(const Eigen::Vector2d& tilt) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(tilt.y(), Eigen::Vector3d::UnitY()) *
                            Eigen::AngleAxisd(tilt.x(), Eigen::Vector3d::UnitX()));
}

double decay(double value, double dt, double time_constant) { return value - dt / time_constant * value; }

}  // namespace

void check_realisation_gains(const RealisationGains& g) {
  const auto non_negative = [](double v) { return std::isfinite(v) && v >= 0.0; };
  const auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  const std::pair<const char*, bool> checks[] = {
      {"wrench_filter", non_negative(g.wrench_filter)},
      {"zmp_margin", non_negative(g.zmp_margin)},
      {"ankle_limit_share", positive(g.ankle_limit_share) && g.ankle_limit_share <= 1.0},
      {"foot_damping_bandwidth", non_negative(g.foot_damping_bandwidth)},
      {"tilt_return_time", positive(g.tilt_return_time)},
      {"max_tilt", non_negative(g.max_tilt)},
      {"force_difference_gain", non_negative(g.force_difference_gain)},
      {"height_return_time", positive(g.height_return_time)},
      {"max_height_difference", non_negative(g.max_height_difference)},
      {"com_admittance", non_negative(g.com_admittance)},
      {"com_return_time", positive(g.com_return_time)},
      {"max_com_offset", non_negative(g.max_com_offset)},
      {"landing_speed", non_negative(g.landing_speed)},
      {"max_landing_depth", non_negative(g.max_landing_depth)},
      {"touchdown_dwell", non_negative(g.touchdown_dwell)},
  };
  for (const auto& [name, ok] : checks) {
    if (!ok) throw std::invalid_argument(fmt::format("stabiliser gain {} out of range", name));
  }
}

bool foot_cop(const SensedFoot& foot, double ground_height, double min_force, Eigen::Vector2d& cop) {
  const Eigen::Vector3d& f = foot.force;
  if (!(f.z() > min_force)) return false;
  // The point of the floor plane about which the foot's horizontal moment vanishes (Kajita et
  // al., "Introduction to Humanoid Robotics", ch. 3), from the torque about the sensor.
  const double d = foot.sensor_position.z() - ground_height;
  cop.x() = foot.sensor_position.x() - (foot.torque.y() + d * f.x()) / f.z();
  cop.y() = foot.sensor_position.y() + (foot.torque.x() - d * f.y()) / f.z();
  return true;
}

SupportRegion contact_support(const StabiliserSettings& s, const RealisationGains& g, const BalanceReference& r,
                              const BalanceMeasurement& m) {
  std::array<Eigen::Vector2d, 2> lower, upper;
  std::array<double, 2> yaw{r.feet.left_yaw, r.feet.right_yaw};
  std::array<bool, 2> loaded{m.feet[0].contact, m.feet[1].contact};
  if (!loaded[0] && !loaded[1]) {
    // In the air (or before any load): the plan's support.
    loaded = {!r.single_support || r.support == StepFoot::Left, !r.single_support || r.support == StepFoot::Right};
  }
  for (std::size_t f = 0; f < 2; ++f) {
    const Eigen::Vector3d& sole = m.feet[f].contact ? m.feet[f].sole_centre : r.feet.of(kFeet[f]);
    holdable_box(s, g, f, sole, yaw[f], lower[f], upper[f]);
  }
  const Eigen::Vector2d origin = Eigen::Vector2d::Zero();
  if (loaded[0] && loaded[1]) {
    return SupportRegion::hull_of_turned_boxes(origin, yaw[0], lower[0], upper[0], origin, yaw[1], lower[1], upper[1]);
  }
  const std::size_t f = loaded[0] ? 0 : 1;
  return SupportRegion::turned_box(origin, yaw[f], lower[f], upper[f]);
}

void realise_zmp(const StabiliserSettings& s, const RealisationGains& g, const BalanceReference& r,
                 const BalanceMeasurement& measured, const Eigen::Vector2d& desired_zmp, RealisationState& st,
                 BalanceCommand& out) {
  const double dt = s.control_period;
  const double min_force = 0.02 * s.weight();  // a CoP is measured above this load

  // 0. The sensors low-passed; the measurement with them in place of the raw readings.
  const double gain = st.filtering && g.wrench_filter > 0.0 ? 1.0 - std::exp(-g.wrench_filter * dt) : 1.0;
  BalanceMeasurement m = measured;
  Eigen::Vector2d zmp_sum = Eigen::Vector2d::Zero();
  double fz_sum = 0.0;
  for (std::size_t f = 0; f < 2; ++f) {
    st.force[f] += gain * (measured.feet[f].force - st.force[f]);
    st.torque[f] += gain * (measured.feet[f].torque - st.torque[f]);
    m.feet[f].force = st.force[f];
    m.feet[f].torque = st.torque[f];
    Eigen::Vector2d cop;
    if (foot_cop(m.feet[f], s.ground_height, 0.0, cop)) {
      zmp_sum += cop * st.force[f].z();
      fz_sum += st.force[f].z();
    }
  }
  st.filtering = true;
  // A foot supports while its detector says it is in contact and its sensor carries load now: the
  // detector's lift-off dwell (which keeps a landing's rattle from counting as a lift-off) would
  // otherwise keep a sole that has left the floor in the support for 10 ms, the desired ZMP and
  // its share of the force under a foot in the air (measured: online drives on step-variation
  // stopped by the IK with preview, mpc, mpc-herdt and dcm; with this rule they complete).
  // A contact the detector has just declared counts once it has held touchdown_dwell: a swing
  // foot's sensor that rings (the humanoid's reads +-190 N at 100 Hz in the air before landing)
  // would otherwise count as an early touchdown, whose landing logic holds the foot where it is.
  for (std::size_t f = 0; f < 2; ++f) {
    const bool loaded = measured.feet[f].contact && measured.feet[f].force.z() > min_force;
    st.contact_held[f] = loaded ? st.contact_held[f] + dt : 0.0;
    m.feet[f].contact = loaded && st.contact_held[f] >= g.touchdown_dwell - 1e-12;
  }
  m.zmp_defined = fz_sum > min_force;
  if (m.zmp_defined) m.zmp = zmp_sum / fz_sum;

  // 1. Clamp into what the loaded soles and their ankles can hold.
  const SupportRegion support = contact_support(s, g, r, m);
  out.desired_zmp = support.closest_point(desired_zmp);
  out.zmp_saturated = (out.desired_zmp - desired_zmp).squaredNorm() > 0.0;
  const bool left = m.feet[0].contact, right = m.feet[1].contact;
  if (left != right) {
    out.single_support = true;
    out.support = left ? StepFoot::Left : StepFoot::Right;
  } else if (left && right) {
    out.single_support = false;
  }

  // 2. Distribution in double support, in closed form with the least ankle torque: the load share
  // alpha places p_d's projection on the segment between the two ankles, both soles' CoPs move
  // by the rest of p_d's offset from that segment (so alpha p_L + (1 - alpha) p_R = p_d), each
  // then clamped into what its ankle holds.
  std::array<Eigen::Vector2d, 2> cop_desired{out.desired_zmp, out.desired_zmp};
  std::array<double, 2> share{left ? 1.0 : 0.0, right ? 1.0 : 0.0};
  if (left && right) {
    std::array<Eigen::Vector2d, 2> ankle;
    for (std::size_t f = 0; f < 2; ++f) {
      ankle[f] = m.feet[f].sole_centre.head<2>() + heading(r.feet.yaw_of(kFeet[f])) * s.ankle_from_sole[f].head<2>();
    }
    const Eigen::Vector2d span = ankle[0] - ankle[1];
    const double length2 = span.squaredNorm();
    const double alpha =
        length2 > 1e-12 ? std::clamp((out.desired_zmp - ankle[1]).dot(span) / length2, 0.0, 1.0) : 0.5;
    const Eigen::Vector2d offset = out.desired_zmp - (alpha * ankle[0] + (1.0 - alpha) * ankle[1]);
    for (std::size_t f = 0; f < 2; ++f) {
      Eigen::Vector2d lo, hi;
      const double yaw = r.feet.yaw_of(kFeet[f]);
      holdable_box(s, g, f, m.feet[f].sole_centre, yaw, lo, hi);
      cop_desired[f] = SupportRegion::turned_box(Eigen::Vector2d::Zero(), yaw, lo, hi).closest_point(ankle[f] + offset);
    }
    share = {alpha, 1.0 - alpha};
  }

  // 3. Foot damping on every loaded sole, in the foot's frame.
  for (std::size_t f = 0; f < 2; ++f) {
    const double yaw = r.feet.yaw_of(kFeet[f]);
    Eigen::Vector2d& tilt = st.tilt[f];
    Eigen::Vector2d cop;
    const SensedFoot& foot = m.feet[f];
    if (g.foot_damping_bandwidth > 0.0 && foot.contact && foot_cop(foot, s.ground_height, min_force, cop)) {
      const double fz = foot.force.z();
      const AnkleStiffness& k = s.ankle_stiffness[f];
      // Toe down (pitch > 0) moves the CoP forward; the +y edge down (roll < 0) moves it to +y.
      const Eigen::Vector2d error = heading(yaw).transpose() * (cop_desired[f] - cop);
      if (k.roll > 0.0) tilt.x() += dt * (-g.foot_damping_bandwidth * fz * error.y() / k.roll);
      if (k.pitch > 0.0) tilt.y() += dt * (g.foot_damping_bandwidth * fz * error.x() / k.pitch);
    }
    tilt.x() = std::clamp(decay(tilt.x(), dt, g.tilt_return_time), -g.max_tilt, g.max_tilt);
    tilt.y() = std::clamp(decay(tilt.y(), dt, g.tilt_return_time), -g.max_tilt, g.max_tilt);
    out.foot_tilt[f] = tilt;
    out.foot_orientation[f] = heading_rotation(yaw) * tilt_rotation(tilt);
  }

  // 4. Foot force difference in double support.
  if (g.force_difference_gain > 0.0 && left && right) {
    const double fz = m.feet[0].force.z() + m.feet[1].force.z();
    const double desired = (share[0] - share[1]) * fz;
    const double difference = m.feet[0].force.z() - m.feet[1].force.z();
    st.height_difference += dt * (-g.force_difference_gain * (desired - difference));
  }
  st.height_difference = std::clamp(decay(st.height_difference, dt, g.height_return_time), -g.max_height_difference,
                                    g.max_height_difference);
  out.foot_height_difference = st.height_difference;
  out.feet.left.z() += 0.5 * st.height_difference;
  out.feet.right.z() -= 0.5 * st.height_difference;

  // 5. COM admittance on the measured ZMP.
  if (g.com_admittance > 0.0 && m.zmp_defined) {
    st.com_offset += dt * (-g.com_admittance * (out.desired_zmp - m.zmp));
  }
  for (int a = 0; a < 2; ++a) {
    st.com_offset(a) = std::clamp(decay(st.com_offset(a), dt, g.com_return_time), -g.max_com_offset, g.max_com_offset);
  }
  out.com.head<2>() += st.com_offset;
  out.com_offset << st.com_offset, 0.0;

  // 6. Landing: by contact, not by the clock.
  for (std::size_t f = 0; f < 2; ++f) {
    const StepFoot foot = kFeet[f];
    const bool contact = m.feet[f].contact;
    const bool swinging = r.single_support && r.support != foot;  // the plan has it in the air
    double& offset = st.landing_offset[f];
    bool& airborne = st.airborne[f];
    if (contact) airborne = false;
    if (swinging && !contact) airborne = true;
    if (swinging) {
      if (contact && r.swing_vertical_velocity < 0.0) {
        offset -= dt * r.swing_vertical_velocity;  // early touchdown: the plan's further descent cancelled
      } else if (!contact) {
        offset = decay(offset, dt, g.height_return_time);
      }
    } else if (airborne) {
      offset -= dt * g.landing_speed;  // the plan has landed it, its sensor has not: seek the floor
    } else {
      offset = decay(offset, dt, g.height_return_time);
    }
    offset = std::clamp(offset, -g.max_landing_depth, g.max_landing_depth);
    out.feet.of(foot).z() += offset;
  }
}

}  // namespace pedilab
