#pragma once
// Settings of the simulated robot (MujocoRobot): physics step, servo gains, foot friction and the
// guards against divergence. Values, with documented defaults; nothing here is robot-specific.

namespace pedilab {

struct MujocoRobotSettings {
  double timestep = 0.0005;   // physics step [s]; the joint servos run at this rate
  int substeps = 2;           // physics steps per control period (control period 1 ms)
  // Joint servos: tau = kp (q_ref - q) + kd (qd_ref - qd), saturated at the actuator's limits.
  // Stiff position servos: the planned walks need nearly the rated torque at the hips, and a
  // softer servo (kp of a few hundred) sags there until the stance foot rolls and the swing foot
  // lands early; with these the forward walk is tracked within a few millimetres of COM.
  double stiffness = 3000.0;  // kp [N m/rad]
  double damping = 2.0;       // kd [N m s/rad]
  // A servo computed once per physics step is stable only while h^2 kp / I + 2 h kd / I < 4 (I the
  // joint's inertia, h the timestep). Joints moving light links (wrists, the ankles of a swinging
  // foot) would violate that: both their gains are scaled down to reach this share of the limit,
  // with I the joint's smallest inertia, the free-floating robot's (the diagonal of its mass
  // matrix at the nominal posture).
  double stability_share = 0.5;
  // Sliding friction of the soles on the floor (rubber on a hard floor).
  double friction = 0.9;
  // Torsional friction of the sole contacts [m] (MuJoCo's condim 4): resists the sole spinning.
  double torsional_friction = 0.005;
  // Contact softness of the soles on the floor: MuJoCo's solref time constant [s] (>= 2 timesteps;
  // MuJoCo's default 0.02 lets a loaded sole sink and roll by millimetres), critically damped.
  double contact_time_constant = 0.002;
  // A sole (or the floor as a whole) carrying less than this share of the robot's weight counts
  // as unloaded: no ZMP, not in contact for the slip measure.
  double contact_threshold_share = 0.02;
  // |velocity| beyond this in any coordinate [rad/s or m/s] is a diverging simulation.
  double max_speed = 1e3;
};

}  // namespace pedilab
