"""Planners written in Python: subclass Planner, implement plan(interval), register it.

plan(interval) receives one interval of both axes (pedilab.Interval; every array is [x, y]):
omega, T, beta, the initial COM state x0, v0, the desired boundary values dxZ0, dxZT, dxGT, dvT
of eq. (23)-(26), the weights q (2 x 4), the step (foot, target, lift), the feet at t = 0 and T,
the sole size and the commands ahead. It returns the ZMP of the interval, as one of:

  * an array (m+1, 2): the ZMP (x, y) at t = 0, T/m, ..., T, linear in between (m >= 1);
  * ZmpKnots(t, zmp): the same at the knot times t (from 0 to T, increasing);
  * ZmpCubics(t0, coefficients): pieces starting at t0 (m,), t0[0] = 0, each a cubic
    c0 + c1 tau + c2 tau^2 + c3 tau^3 in its local time tau, coefficients (m, 2, 4) per axis.

The COM is the exact LIPM response to that ZMP from the interval's initial state, computed in
C++: the initial state is met and the model satisfied by construction. A NaN or a malformed
return is refused with an error naming the planner; an exception raised by plan() becomes a
RuntimeError naming it. plan() should depend on its interval only (the conformance checks test
that the same interval gives the same plan). Set interval.status ("iteration_limit", ...) and
interval.iterations if the planner's own solve did not converge.
"""

from typing import NamedTuple

import numpy as np


class ZmpKnots(NamedTuple):
    t: np.ndarray    # (m+1,) knot times from 0 to T
    zmp: np.ndarray  # (m+1, 2) ZMP (x, y) at the knots, linear in between


class ZmpCubics(NamedTuple):
    t0: np.ndarray            # (m,) piece start times, t0[0] = 0
    coefficients: np.ndarray  # (m, 2, 4): per piece and axis c0..c3 in the piece's local time


class Planner:
    """Base class of a planner written in Python (see the module's documentation)."""

    def plan(self, interval):
        raise NotImplementedError(f"{type(self).__name__} must implement plan(interval)")
