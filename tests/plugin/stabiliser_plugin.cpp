// A plugin that registers a stabiliser: com-shift passes the plan's references through with the
// COM target moved sideways by a constant (option shift_y). A drive with it takes the closed-loop
// path, and what it did is known exactly: sim.csv's com_offset_y is the shift.
#include "core/planning/plugin.hpp"

namespace {

using namespace pedilab;

struct ComShiftOptions {
  double shift_y = 0.0;  // [m]
};

OptionsSchema<ComShiftOptions> com_shift_schema() {
  OptionsSchema<ComShiftOptions> schema;
  schema.real("shift_y", &ComShiftOptions::shift_y,
              {.lower = -0.01, .upper = 0.01, .unit = "m", .doc = "the COM target's constant sideways shift"});
  return schema;
}

class ComShiftStabiliser final : public StabiliserWith<StabiliserWorkspace> {
 public:
  ComShiftStabiliser(const StabiliserSettings& settings, const ComShiftOptions& options)
      : StabiliserWith(settings), shift_y_(options.shift_y) {}

 protected:
  void reset_state(const BalanceReference&, const BalanceMeasurement&, StabiliserWorkspace&) const override {}
  void stabilise(const BalanceReference&, const BalanceMeasurement&, StabiliserWorkspace&,
                 BalanceCommand& out) const override {
    out.com.y() += shift_y_;
    out.com_offset.y() = shift_y_;
  }

 private:
  double shift_y_;
};

}  // namespace

PEDILAB_PLUGIN(registries) {
  registries.stabilisers.add({"com-shift", "test: the references passed through, the COM target shifted sideways",
                              StabiliserTraits{.reference = "tests/plugin/stabiliser_plugin.cpp", .feedback = false},
                              com_shift_schema().descriptors(), typed_factory<ComShiftStabiliser>(com_shift_schema())});
}
