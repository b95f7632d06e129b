#pragma once
// What the simulated robot runs with where robot.yaml's `driver:` says nothing: the model's own
// values (an MJCF's sole-floor contact and timestep) and pedilab's stated defaults for what the
// model cannot give (a URDF has no physics options; a torque motor has no gains).
//
// - Contact (friction, torsional friction, softness): what MuJoCo gives the model's soles on its
//   floor plane, combined as MuJoCo combines two geoms (engine_collision_driver.c): the geom of
//   higher priority decides; at equal priority condim and friction are the larger of the two and
//   solref the solmix-weighted mean (the smaller, elementwise, when one is in the direct form); an
//   explicit <pair> of a sole and the floor replaces the combination with its own values. The
//   torsional friction counts only with condim >= 4. Both soles (every geom of each foot body) must
//   agree, or robot.yaml gives the setting.
// - Physics step: the control period is pedilab's, kControlPeriod. The step is the model's
//   <option timestep> where it divides the period and keeps every servo within the stability rule
//   (MujocoRobotSettings::stability_share) and the contact time constant at least two steps; else
//   pedilab's, kDefaultTimestep, or the largest period / n below it (and below the model's) that
//   keeps them (n up to kMaxSubsteps; beyond, the stability reduction cuts gains), with a note. Not
//   1 ms, though it divides the period: measured on the humanoid (5 ms in its original MJCF), the
//   servos' loads reach 1.6 of the rule's 2 there and the online walk's COM error max grows from
//   18 to 46 mm; UT-mu2 with derived gains falls at 1 ms and walks at 0.5 ms. A URDF has no step:
//   pedilab's.
// - Motor gains (a <motor>, or a URDF's torque motors, without robot.yaml gains): the joint's full
//   torque (the smaller side of its limit, RobotJoint::torque_limit) at an error of
//   kDerivedGainFullTorqueError, critically damped on its inertia I, the diagonal of the
//   free-floating robot's mass matrix at the nominal posture (the joint's inertia with every other
//   coordinate held, armature included: the I the stability rule takes): kp = tau_max / 0.01 rad,
//   kd = 2 sqrt(kp I), the rule of the humanoid MJCF's own servos. The stiffness follows the joint's
//   strength, which is what a stance joint needs (the inertia of its own subtree says nothing about
//   the body it carries). Capped where that servo would break the stability rule at the step: kp at
//   most I (x / h)^2 with (x)^2 + 4 x = 4 stability_share (x = 0.449), the stiffest critically
//   damped servo the explicit step keeps stable. Derived gains follow the step; the step does not
//   follow them.

namespace pedilab {

inline constexpr double kControlPeriod = 1e-3;  // [s]: the drive's control period, every robot

// pedilab's defaults for settings neither robot.yaml nor the model gives (a URDF's contact and step):
// rubber soles on a hard floor, a stiff contact (MuJoCo's own default, 0.02 s, lets a loaded sole sink
// and roll by millimetres), the step UT-mu2 and MuJoCo's humanoid were measured at.
inline constexpr double kDefaultFriction = 0.9;
inline constexpr double kDefaultTorsionalFriction = 0.005;   // [m]
inline constexpr double kDefaultContactTimeConstant = 0.002;  // [s], critically damped
inline constexpr double kDefaultTimestep = 0.0005;           // [s]: where the model's will not do
inline constexpr int kMaxSubsteps = 10;                      // the smallest step searched: 0.1 ms

// Derived motor gains: the joint's full torque at this error [rad].
inline constexpr double kDerivedGainFullTorqueError = 0.01;

}  // namespace pedilab
