#pragma once
// Value types of one horizontal axis of the mass-concentrated (LIPM) model, in the paper's terms.
// The y axis uses the same types as x (paper eq. (3) and (4) are identical in form).

namespace pedilab {

// COM state on one axis: position xG [m] and velocity vG [m/s].
struct AxisState {
  double position = 0.0;
  double velocity = 0.0;
};

// The four relaxed boundary values xi of eq. (16), velocities in m/s (not scaled by omega).
struct BoundaryValues {
  double zmp_start = 0.0;     // xZ0: ZMP at t = 0 (the kick)
  double zmp_end = 0.0;       // xZT: ZMP at t = T (carried into the support sole)
  double com_end = 0.0;       // xGT: COM position at t = T
  double velocity_end = 0.0;  // vT:  COM velocity at t = T
};

// Diagonal of Q in eq. (QP). The cost weighs deviations by Q^-1, so a LARGER q_i lets that value
// stray MORE from its desired value (q1: xZ0, q2: xZT, q3: xGT, q4: vT).
struct RelaxationWeights {
  double q1 = 10.0;
  double q2 = 0.1;
  double q3 = 1.0;
  double q4 = 20.0;
};

// One interval of one axis: "given omega, T, beta, the initial state and the desired boundary
// values with weights". The initial state is met exactly; the rest is relaxed.
struct IntervalProblem {
  double omega = 0.0;  // sqrt(g / (zG0 - zZ)) [1/s], held constant over the interval
  double T = 0.0;      // interval length [s]
  double beta = 0.0;   // kick responsivity of the ZMP function (10), > 0
  AxisState initial;   // xG0, vG0
  BoundaryValues desired;  // dxZ0, dxZT, dxGT, dvT
  RelaxationWeights weights;
};

}  // namespace pedilab
