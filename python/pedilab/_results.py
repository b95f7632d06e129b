"""What pedilab's calls return: objects with numpy arrays as attributes, and tables."""

import numpy as np


class _Result:
    """Attributes from a dict of the C++ results; repr lists them with their shapes."""

    def __init__(self, fields):
        self.__dict__.update(fields)

    def __repr__(self):
        parts = []
        for key, value in self.__dict__.items():
            if isinstance(value, np.ndarray):
                parts.append(f"{key}: {value.dtype}{list(value.shape)}")
            elif isinstance(value, (list, dict)):
                parts.append(f"{key}: {type(value).__name__}[{len(value)}]")
        return f"{type(self).__name__}({', '.join(parts)})"


class PlanResult(_Result):
    """pedilab.plan's result: trajectory.csv's columns (t, interval, com, com_velocity,
    com_acceleration, zmp, left_foot, right_foot, zmp_margin, support), intervals (intervals.csv's
    rows as dicts), metrics (metrics.json), and with whole_body: joint_names, q_columns, q
    (base pose then joints, as joints.csv), whole_body_t, stretch, dynamics_zmp, fz, torques."""


class DriveResult(_Result):
    """pedilab.drive's result: sim.csv's columns (t, interval, holding, com, com_velocity,
    planned_com, base_position, base_orientation (w, x, y, z), zmp (NaN while the floor carries
    nothing), planned_zmp, fz_left, fz_right, push, zmp_sensed (from the ankle sensors; NaN while
    they carry nothing), fz_sensed_left, fz_sensed_right, contact (left, right: 1 in contact),
    torques; the stabiliser's signals, zero for an open-loop drive: desired_zmp, dcm_error,
    com_offset, tilt_left and tilt_right (roll, pitch), foot_height_difference, zmp_saturated),
    joint_names, intervals and footsteps (the drive's intervals.csv and footsteps.csv rows) and
    metrics (metrics.json: fell, end, landings, sensing, stabiliser, comparison, ...)."""

    @property
    def fell(self):
        return bool(self.metrics["fell"])


class ConformanceReport(_Result):
    """pedilab.check_planner's result: planner, scenarios, checks (run), failures (dicts with
    check, scenario, message); passed is True when there are none."""

    @property
    def passed(self):
        return not self.failures

    def __bool__(self):
        return self.passed

    def assert_passed(self):
        """Raises AssertionError listing every failure."""
        if self.failures:
            lines = [f"{f['check']} on {f['scenario'] or '(settings)'}: {f['message']}" for f in self.failures]
            raise AssertionError(f"{self.planner} fails {len(lines)} conformance checks:\n  " + "\n  ".join(lines))


def table(columns):
    """A pandas DataFrame of the columns when pandas is installed, else the dict of arrays."""
    try:
        import pandas
    except ImportError:
        return columns
    return pandas.DataFrame(columns, copy=False)
