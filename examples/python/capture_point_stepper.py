"""A capture-point stepper written in Python: a pedilab planner in about 20 lines.

Per axis the ZMP is a straight line from the desired kick ZMP dxZ0 (eq. (25)) to the end point
that takes the capture point xi = x + v / omega exactly to the goal's, xi_T = dxGT + dvT / omega.
With xi' = omega (xi - p) and p linear from p0 to p1 over T, xi(T) = E xi0 - a p0 - b p1 (E =
e^{omega T}), so p1 follows in closed form. Only the diverging component of the goal is steered
(the convergent one takes care of itself), nothing holds p1 in the support sole, and the COM is
the exact LIPM response to that ZMP, computed by pedilab in C++.
"""

import numpy as np

import pedilab


class CapturePointStepper(pedilab.Planner):
    def plan(self, interval):
        w, T = interval.omega, interval.T
        E = np.exp(w * T)
        b = (E - 1) / (w * T) - 1  # xi(T)'s weight of the end ZMP ...
        a = (E - 1) - b            # ... and of the start ZMP
        xi0 = interval.x0 + interval.v0 / w
        xiT = interval.dxGT + interval.dvT / w
        p0 = interval.dxZ0
        p1 = (E * xi0 - a * p0 - xiT) / b
        return np.array([p0, p1])


def register(name="capture-point"):
    """Registers the stepper (once) and returns its name."""
    if name not in dict(pedilab.planners()):
        pedilab.register_planner(name, "capture-point stepper in Python: a ZMP line steering the DCM onto the goal's",
                                 CapturePointStepper, reference="examples/python/capture_point_stepper.py")
    return name
