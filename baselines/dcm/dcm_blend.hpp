#pragma once
// The VRP polynomials of the DCM planner on one axis, as ZMP coefficients c0..c3 of a LipmPiece
// (local time tau from the piece's start). With the DCM xi = x + x'/w, the LIPM x'' = w^2 (x - r)
// reads xi' = w (xi - r) and x' = -w (x - xi).

#include <array>

namespace pedilab {

// Englsberger's continuous double support: the DCM is the cubic Hermite q from xi0 at tau = 0 to
// xi1 at `duration`, its velocities those of the VRPs r0 and r1 there (q' = w (q - r)), and the
// VRP is r = q - q'/w, a cubic from r0 to r1. A COM starting with the DCM xi0 (x0 + v0/w = xi0)
// then has the DCM q exactly: the unstable mode's coefficient is zero.
std::array<double, 4> hermite_blend_vrp(double omega, double duration, double xi0, double r0, double xi1, double r1);

// The cubic VRP from r0 that brings the COM from (x0, v0) to rest on `target` at T with the VRP
// there as well: x(T) = target, x'(T) = 0, r(T) = target, three linear conditions on c1..c3.
std::array<double, 4> settling_vrp(double omega, double T, double x0, double v0, double r0, double target);

}  // namespace pedilab
