// Planners written in Python. A Python object with a method plan(interval) becomes a registered
// planner (family External) through an adapter that derives from PlannerWith like every C++
// planner, so the shared steps of Planner::plan (command checks, the desired boundary values,
// omega, the vertical COM, the swing foot, lift-off, the NaN guard) stay in C++. The adapter
// takes the GIL, hands Python the interval problem of both axes as numpy arrays, and builds the
// trajectories from the ZMP it returns: piecewise linear through knots, or cubic pieces. The COM
// is the exact LIPM response to that ZMP from the interval's initial state, computed here, so the
// initial state is met and the model satisfied by construction; Python only chooses the ZMP.
#include <cmath>
#include <memory>

#include <fmt/format.h>
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "experiments/registry/default_registries.hpp"
#include "python/bindings.hpp"

namespace pedilab::python {

namespace {

// A Python planner's failure: an exception it raised, or a ZMP it returned that is malformed.
class PythonPlannerError : public std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A reference to a Python object that may be dropped on any thread, and not at all once the
// interpreter is gone: the registries are static and outlive it.
using SharedPyObject = std::shared_ptr<py::object>;

SharedPyObject share(py::object object) {
  return SharedPyObject(new py::object(std::move(object)), [](py::object* p) {
    if (Py_IsInitialized()) {
      py::gil_scoped_acquire gil;
      delete p;
    } else {
      p->release();  // the interpreter has finalised: nothing left to decrement
      delete p;
    }
  });
}

// What plan(interval) receives: one interval of both axes ([x, y] in every array).
struct IntervalView {
  double omega = 0.0, T = 0.0, beta = 0.0, lift = 0.0, com_height = 0.0;
  Eigen::Vector2d x0, v0;                  // initial COM position and velocity
  Eigen::Vector2d dxZ0, dxZT, dxGT, dvT;   // the desired boundary values, eq. (23)-(26)
  Eigen::Matrix<double, 2, 4, Eigen::RowMajor> q;  // the command's weights q1..q4 per axis
  std::string foot;                        // L, R (the kicking foot) or S
  Eigen::Vector3d target;                  // L/R: the landing sole centre; S: the COM target
  Eigen::Vector3d left_foot, right_foot;   // sole centres at t = 0
  Eigen::Vector3d left_foot_end, right_foot_end;  // at t = T (the kicking foot landed)
  Eigen::Vector2d sole;                    // the sole rectangle's length (x) and width (y)
  std::optional<Eigen::Vector2d> com_acceleration;  // as the previous interval ended (None first)
  std::vector<StepCommand> commands;       // this interval's command and those after it
  // Set by plan() if it wants to: how its own solve went.
  std::string status = "solved";
  int iterations = 0;
};

IntervalView view_of(const PlanRequest& request, const IntervalPlan& out, const SoleGeometry& sole) {
  IntervalView v;
  const StepCommand& c = out.command;
  v.omega = out.omega;
  v.T = out.T;
  v.beta = c.beta;
  v.lift = c.lift;
  v.com_height = c.com_height;
  for (int a = 0; a < 2; ++a) {
    const IntervalProblem& p = out.axes[static_cast<std::size_t>(a)].problem;
    v.x0(a) = p.initial.position;
    v.v0(a) = p.initial.velocity;
    v.dxZ0(a) = p.desired.zmp_start;
    v.dxZT(a) = p.desired.zmp_end;
    v.dxGT(a) = p.desired.com_end;
    v.dvT(a) = p.desired.velocity_end;
    v.q.row(a) << p.weights.q1, p.weights.q2, p.weights.q3, p.weights.q4;
  }
  v.foot = to_string(c.foot);
  v.target = c.target;
  v.left_foot = out.start.feet.left;
  v.right_foot = out.start.feet.right;
  v.left_foot_end = out.feet_end.left;
  v.right_foot_end = out.feet_end.right;
  v.sole = {sole.length, sole.width};
  v.com_acceleration = request.state.com_acceleration;
  v.commands.assign(request.commands.begin(), request.commands.end());
  return v;
}

py::dict command_dict(const StepCommand& c) {
  py::dict d;
  d["foot"] = to_string(c.foot);
  d["target"] = std::vector<double>{c.target.x(), c.target.y(), c.target.z()};
  d["T"] = c.T;
  d["beta"] = c.beta;
  d["lift"] = c.lift;
  d["com_height"] = c.com_height;
  d["alpha"] = std::vector<double>{c.alpha.x(), c.alpha.y()};
  return d;
}

SolveStatus parse_status(const std::string& text) {
  for (SolveStatus s : {SolveStatus::Solved, SolveStatus::IterationLimit, SolveStatus::Infeasible,
                        SolveStatus::NumericalFailure}) {
    if (text == to_string(s)) return s;
  }
  throw PythonPlannerError(fmt::format(
      "interval.status = '{}': must be solved, iteration_limit, infeasible or numerical_failure", text));
}

// The ZMP plan() returned, as pieces of both axes: start times and cubic coefficients.
struct ZmpPieces {
  std::vector<double> t0;
  std::vector<std::array<std::array<double, 4>, 2>> poly;  // [piece][axis][c0..c3]
};

using Doubles = py::array_t<double, py::array::c_style | py::array::forcecast>;

Doubles as_doubles(const py::handle& value, const char* what) {
  Doubles array = Doubles::ensure(value);
  if (!array) throw PythonPlannerError(fmt::format("{} is not an array of numbers", what));
  return array;
}

std::string shape_of(const py::array& a) {
  std::string s;
  for (py::ssize_t i = 0; i < a.ndim(); ++i) s += fmt::format("{}{}", i ? ", " : "", a.shape(i));
  return "(" + s + (a.ndim() == 1 ? ",)" : ")");
}

// Refuses NaN and infinity, naming the element: "the ZMP is not finite: zmp[3, 1] = nan".
void require_finite(const Doubles& a, const char* what, const char* name) {
  const double* data = a.data();
  for (py::ssize_t i = 0; i < a.size(); ++i) {
    if (std::isfinite(data[i])) continue;
    std::string index;
    for (py::ssize_t d = a.ndim() - 1, rest = i; d >= 0; rest /= a.shape(d), --d) {
      index = fmt::format("{}{}", rest % a.shape(d), index.empty() ? "" : ", " + index);
    }
    throw NumericalError(fmt::format("{} is not finite: {}[{}] = {}", what, name, index, data[i]));
  }
}

// Knots: the ZMP at times t (from 0 to T, increasing), linear in between.
ZmpPieces from_knots(const Doubles& t, const Doubles& zmp, double T) {
  const py::ssize_t knots = zmp.shape(0);
  ZmpPieces out;
  for (py::ssize_t i = 0; i + 1 < knots; ++i) {
    const double dt = t.at(i + 1) - t.at(i);
    if (!(dt > 0.0)) throw PythonPlannerError(fmt::format("the knot times must increase, t[{}] = {} then {}", i, t.at(i), t.at(i + 1)));
    out.t0.push_back(t.at(i));
    std::array<std::array<double, 4>, 2> p{};
    for (py::ssize_t a = 0; a < 2; ++a) {
      p[static_cast<std::size_t>(a)] = {zmp.at(i, a), (zmp.at(i + 1, a) - zmp.at(i, a)) / dt, 0.0, 0.0};
    }
    out.poly.push_back(p);
  }
  if (t.at(0) != 0.0 || std::abs(t.at(knots - 1) - T) > 1e-9) {
    throw PythonPlannerError(fmt::format("the knot times must run from 0 to T = {}, got {} to {}", T, t.at(0), t.at(knots - 1)));
  }
  return out;
}

ZmpPieces read_zmp(const py::object& result, double T) {
  if (py::hasattr(result, "coefficients")) {  // ZmpCubics(t0, coefficients)
    const Doubles t0 = as_doubles(result.attr("t0"), "ZmpCubics.t0");
    const Doubles c = as_doubles(result.attr("coefficients"), "ZmpCubics.coefficients");
    if (t0.ndim() != 1 || t0.shape(0) < 1 || c.ndim() != 3 || c.shape(0) != t0.shape(0) || c.shape(1) != 2 || c.shape(2) != 4) {
      throw PythonPlannerError(fmt::format("ZmpCubics needs t0 (m,) and coefficients (m, 2, 4), got {} and {}",
                                           shape_of(t0), shape_of(c)));
    }
    require_finite(t0, "ZmpCubics.t0", "t0");
    require_finite(c, "ZmpCubics.coefficients", "coefficients");
    ZmpPieces out;
    for (py::ssize_t i = 0; i < t0.shape(0); ++i) {
      if (i == 0 ? t0.at(0) != 0.0 : !(t0.at(i) > t0.at(i - 1) && t0.at(i) < T)) {
        throw PythonPlannerError(fmt::format("ZmpCubics.t0 must start at 0 and increase within T = {}, t0[{}] = {}", T, i, t0.at(i)));
      }
      out.t0.push_back(t0.at(i));
      std::array<std::array<double, 4>, 2> p{};
      for (py::ssize_t a = 0; a < 2; ++a) {
        for (py::ssize_t k = 0; k < 4; ++k) p[static_cast<std::size_t>(a)][static_cast<std::size_t>(k)] = c.at(i, a, k);
      }
      out.poly.push_back(p);
    }
    return out;
  }
  const bool timed = py::hasattr(result, "t") && py::hasattr(result, "zmp");  // ZmpKnots(t, zmp)
  const Doubles zmp = as_doubles(timed ? result.attr("zmp") : result, "the ZMP");
  if (zmp.ndim() != 2 || zmp.shape(0) < 2 || zmp.shape(1) != 2) {
    throw PythonPlannerError(fmt::format("the ZMP must be an array (m+1, 2) of knots (x, y), m >= 1, got shape {}", shape_of(zmp)));
  }
  require_finite(zmp, "the ZMP", "zmp");
  if (!timed) {
    std::vector<double> uniform(static_cast<std::size_t>(zmp.shape(0)));
    for (std::size_t i = 0; i < uniform.size(); ++i) uniform[i] = T * static_cast<double>(i) / static_cast<double>(uniform.size() - 1);
    uniform.back() = T;
    return from_knots(Doubles(static_cast<py::ssize_t>(uniform.size()), uniform.data()), zmp, T);
  }
  const Doubles t = as_doubles(result.attr("t"), "ZmpKnots.t");
  if (t.ndim() != 1 || t.shape(0) != zmp.shape(0)) {
    throw PythonPlannerError(fmt::format("ZmpKnots.t must have one time per knot: {} for {}", shape_of(t), shape_of(zmp)));
  }
  require_finite(t, "ZmpKnots.t", "t");
  return from_knots(t, zmp, T);
}

struct NoWorkspace final : PlannerWorkspace {};

class PythonPlanner final : public PlannerWith<NoWorkspace> {
 public:
  PythonPlanner(const PlannerSettings& settings, std::string name, SharedPyObject instance)
      : PlannerWith(settings), name_(std::move(name)), instance_(std::move(instance)) {}

 private:
  void plan_axes(const PlanRequest& request, NoWorkspace&, IntervalPlan& out) const override {
    py::gil_scoped_acquire gil;  // the caller released it (plan, drive, run, check_planner)
    try {
      py::object interval = py::cast(view_of(request, out, settings().sole));
      py::object zmp;
      try {
        zmp = instance_->attr("plan")(interval);
      } catch (py::error_already_set& e) {
        throw PythonPlannerError(fmt::format("plan() raised {}", e.what()));
      }
      const ZmpPieces pieces = read_zmp(zmp, out.T);
      const IntervalView& written = interval.cast<const IntervalView&>();
      build(pieces, out);
      out.diagnostics = {};
      out.diagnostics.status = parse_status(written.status);
      out.diagnostics.iterations = written.iterations;
      out.diagnostics.detail = "python planner";
    } catch (const PythonPlannerError& e) {
      throw PythonPlannerError(fmt::format("python planner '{}': {}", name_, e.what()));
    } catch (const NumericalError& e) {
      throw NumericalError(fmt::format("python planner '{}': {}", name_, e.what()));
    }
  }

  // Each axis: the pieces chained from the initial state, the COM the exact LIPM response.
  static void build(const ZmpPieces& pieces, IntervalPlan& out) {
    for (std::size_t a = 0; a < 2; ++a) {
      AxisPlan& axis = out.axes[a];
      axis.trajectory.reset(out.omega, out.T);
      double position = axis.problem.initial.position, velocity = axis.problem.initial.velocity;
      for (std::size_t i = 0; i < pieces.t0.size(); ++i) {
        const LipmPiece piece = AxisTrajectory::piece_from_state(out.omega, pieces.t0[i], position, velocity, pieces.poly[i][a]);
        axis.trajectory.add_piece(piece);
        if (i + 1 < pieces.t0.size()) {
          const AxisSample end = evaluate_piece(piece, out.omega, pieces.t0[i + 1] - pieces.t0[i]);
          position = end.position;
          velocity = end.velocity;
        }
      }
      axis.planned = trajectory_boundary(axis.trajectory);
    }
  }

  std::string name_;
  SharedPyObject instance_;
};

py::object make_instance(const py::object& factory, const OptionDescriptors& descriptors, const OptionValues& values,
                         const std::string& name) {
  py::dict kwargs;
  for (const OptionDescriptor& d : descriptors.all()) {
    const double v = values.at(d.key);
    kwargs[py::str(d.key)] = d.kind == OptionKind::Flag      ? py::object(py::bool_(v != 0.0))
                             : d.kind == OptionKind::Integer ? py::object(py::int_(static_cast<long long>(v)))
                                                             : py::object(py::float_(v));
  }
  py::object instance;
  try {
    instance = factory(**kwargs);
  } catch (py::error_already_set& e) {
    throw PythonPlannerError(fmt::format("python planner '{}': its factory raised {}", name, e.what()));
  }
  if (!py::hasattr(instance, "plan")) {
    throw std::invalid_argument(fmt::format("python planner '{}': the factory made {}, which has no plan(interval)", name,
                                            py::repr(instance).cast<std::string>()));
  }
  return instance;
}

// options: {key: default} or {key: {"default": d, "lower": l, "upper": u, "unit": "", "doc": "",
// "kind": "real" | "integer" | "flag", "log_scale": False}}.
OptionDescriptors descriptors_of(const py::dict& options) {
  std::vector<OptionDescriptor> out;
  for (const auto& [key, spec] : options) {
    OptionDescriptor d;
    d.key = py::str(key).cast<std::string>();
    const std::string where = "options." + d.key;
    if (!py::isinstance<py::dict>(spec)) {
      d.default_value = spec.cast<double>();
    } else {
      const py::dict s = spec.cast<py::dict>();
      for (const auto& [k, unused] : s) {
        const std::string field = py::str(k).cast<std::string>();
        if (field != "default" && field != "lower" && field != "upper" && field != "unit" && field != "doc" &&
            field != "kind" && field != "log_scale") {
          throw ConfigError(fmt::format("{}.{}: unknown field (known: default, lower, upper, unit, doc, kind, log_scale)", where, field));
        }
      }
      if (!s.contains("default")) throw ConfigError(where + ".default: missing");
      d.default_value = s["default"].cast<double>();
      const std::string kind = s.contains("kind") ? s["kind"].cast<std::string>() : "real";
      if (kind == "integer") {
        d.kind = OptionKind::Integer;
      } else if (kind == "flag") {
        d.kind = OptionKind::Flag;
        d.range.lower = 0.0;
        d.range.upper = 1.0;
      } else if (kind != "real") {
        throw ConfigError(fmt::format("{}.kind: must be real, integer or flag, got '{}'", where, kind));
      }
      if (s.contains("lower")) d.range.lower = s["lower"].cast<double>();
      if (s.contains("upper")) d.range.upper = s["upper"].cast<double>();
      if (s.contains("unit")) d.range.unit = s["unit"].cast<std::string>();
      if (s.contains("doc")) d.range.doc = s["doc"].cast<std::string>();
      if (s.contains("log_scale")) d.range.log_scale = s["log_scale"].cast<bool>();
    }
    if (const std::string problem = option_value_problem(d, d.default_value); !problem.empty()) {
      throw ConfigError(fmt::format("{}.default: {}", where, problem));
    }
    out.push_back(std::move(d));
  }
  return OptionDescriptors(std::move(out));
}

void register_planner(const std::string& name, const std::string& description, const py::object& factory,
                      const py::object& options, const py::object& zmp_constraint_margin, const std::string& reference) {
  PlannerTraits traits;  // family External
  traits.reference = reference.empty() ? "written in Python" : reference;
  if (!zmp_constraint_margin.is_none()) traits.zmp_constraint = ZmpConstraintTrait{zmp_constraint_margin.cast<double>(), "", 0.0};
  const OptionDescriptors descriptors = options.is_none() ? OptionDescriptors{} : descriptors_of(options.cast<py::dict>());
  make_instance(factory, descriptors, descriptors.defaults(), name);  // refused now rather than at the first plan
  const SharedPyObject shared = share(factory);
  auto make = [name, shared, descriptors](const PlannerSettings& settings,
                                          const OptionValues& values) -> std::unique_ptr<const Planner> {
    check_planner_settings(settings);  // refused before Python is asked for anything
    py::gil_scoped_acquire gil;
    return std::make_unique<PythonPlanner>(settings, name, share(make_instance(*shared, descriptors, values, name)));
  };
  add_registrations(fmt::format("python planner '{}'", name), [&](Registries& r) {
    r.planners.add({name, description, traits, descriptors, make});
  });
}

}  // namespace

void bind_python_planner(py::module_& m) {
  py::class_<IntervalView>(m, "Interval", "one interval of both axes, as a Python planner's plan() receives it")
      .def_readonly("omega", &IntervalView::omega, "sqrt(g / COM height) [1/s]")
      .def_readonly("T", &IntervalView::T, "the interval's length [s]")
      .def_readonly("beta", &IntervalView::beta)
      .def_readonly("lift", &IntervalView::lift)
      .def_readonly("com_height", &IntervalView::com_height, "the COM height at T [m]")
      .def_readonly("x0", &IntervalView::x0, "initial COM position (x, y) [m]")
      .def_readonly("v0", &IntervalView::v0, "initial COM velocity (x, y) [m/s]")
      .def_readonly("dxZ0", &IntervalView::dxZ0, "desired ZMP at t = 0, eq. (25)")
      .def_readonly("dxZT", &IntervalView::dxZT, "desired ZMP at t = T, eq. (26)")
      .def_readonly("dxGT", &IntervalView::dxGT, "desired COM at t = T, eq. (23)")
      .def_readonly("dvT", &IntervalView::dvT, "desired COM velocity at t = T, eq. (24)")
      .def_readonly("q", &IntervalView::q, "the command's weights, (2, 4): q1..q4 of x and of y")
      .def_readonly("foot", &IntervalView::foot, "L or R (the kicking foot), S (stay)")
      .def_readonly("target", &IntervalView::target)
      .def_readonly("left_foot", &IntervalView::left_foot)
      .def_readonly("right_foot", &IntervalView::right_foot)
      .def_readonly("left_foot_end", &IntervalView::left_foot_end)
      .def_readonly("right_foot_end", &IntervalView::right_foot_end)
      .def_readonly("sole", &IntervalView::sole, "the sole rectangle's length and width [m]")
      .def_readonly("com_acceleration", &IntervalView::com_acceleration)
      .def_property_readonly("commands", [](const IntervalView& v) {
        py::list out;
        for (const StepCommand& c : v.commands) out.append(command_dict(c));
        return out;
      }, "this interval's step command and those after it (dicts)")
      .def_readwrite("status", &IntervalView::status, "set it if your solve did not converge")
      .def_readwrite("iterations", &IntervalView::iterations);
  m.def("register_planner", &register_planner, py::arg("name"), py::arg("description"), py::arg("factory"),
        py::arg("options") = py::none(), py::arg("zmp_constraint_margin") = py::none(), py::arg("reference") = "",
        "registers a planner written in Python (see pedilab.register_planner)");
}

}  // namespace pedilab::python
