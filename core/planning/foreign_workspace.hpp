#pragma once
// A planner or interval solver was handed a workspace another one made. Workspaces belong to
// whoever made them (their layout is that configuration's); cf. Pinocchio's model.check(data).

#include <stdexcept>

namespace pedilab {

class ForeignWorkspace : public std::logic_error {
  using std::logic_error::logic_error;
};

}  // namespace pedilab
