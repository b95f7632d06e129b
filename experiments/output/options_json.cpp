#include "experiments/output/options_json.hpp"

namespace pedilab {

nlohmann::json options_json(const OptionDescriptors& descriptors, const OptionValues& values) {
  nlohmann::json out = nlohmann::json::object();
  for (const OptionDescriptor& d : descriptors.all()) {
    const double v = values.at(d.key);
    switch (d.kind) {
      case OptionKind::Flag: out[d.key] = v != 0.0; break;
      case OptionKind::Integer: out[d.key] = static_cast<long long>(v); break;
      case OptionKind::Real: out[d.key] = v; break;
    }
  }
  return out;
}

}  // namespace pedilab
