#include "experiments/cli/list_command.hpp"

#include <algorithm>
#include <ostream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "experiments/cli/exit_codes.hpp"
#include "experiments/registry/default_registries.hpp"

namespace pedilab {

namespace {

nlohmann::json traits_json(const PlannerTraits& t) {
  nlohmann::json j{{"family", t.family}, {"reference", t.reference},
                   {"allocation_free_when_warm", t.allocation_free_when_warm}, {"iterations", t.iterations},
                   {"chooses_footsteps", t.chooses_footsteps}, {"turns", t.turns}};
  if (t.zmp_constraint) {
    j["zmp_constraint"] = {{"margin", t.zmp_constraint->margin},
                           {"margin_option", t.zmp_constraint->margin_option},
                           {"between_samples", t.zmp_constraint->between_samples}};
  }
  if (t.agreement_with_bcr) j["agreement_with_bcr"] = *t.agreement_with_bcr;
  return j;
}

nlohmann::json traits_json(const StabiliserTraits& t) { return {{"reference", t.reference}, {"feedback", t.feedback}}; }
nlohmann::json traits_json(const SteppingTraits& t) {
  return {{"reference", t.reference}, {"feedback", t.feedback}, {"moves_timing", t.moves_timing}};
}

// The word `pedilab list` prints beside an entry's name: a planner's family, a stabiliser's loop,
// what a stepping layer moves.
std::string kind_of(const PlannerTraits& t) { return std::string(t.family); }
std::string kind_of(const StabiliserTraits& t) { return t.feedback ? "feedback" : "open loop"; }
std::string kind_of(const SteppingTraits& t) {
  return !t.feedback ? "commanded" : t.moves_timing ? "place + time" : "place";
}

nlohmann::json options_json(const OptionDescriptors& options) {
  nlohmann::json out = nlohmann::json::array();
  for (const OptionDescriptor& d : options.all()) {
    out.push_back({{"key", d.key},
                   {"kind", d.kind == OptionKind::Real ? "real" : d.kind == OptionKind::Integer ? "integer" : "flag"},
                   {"default", d.default_value},
                   {"range", format_option_range(d)},
                   {"unit", d.range.unit},
                   {"doc", d.range.doc}});
  }
  return out;
}

template <class R>
nlohmann::json registry_json(const R& registry) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& e : registry.entries()) {
    out.push_back({{"name", e.name}, {"description", e.description}, {"traits", traits_json(e.traits)},
                   {"options", options_json(e.options)}});
  }
  return out;
}

template <class R>
void print(std::ostream& out, const char* title, const R& registry, bool with_options) {
  out << title << ":\n";
  std::size_t width = 12;  // the names' column: the longest name's
  for (const auto& e : registry.entries()) width = std::max(width, e.name.size());
  for (const auto& e : registry.entries()) {
    out << fmt::format("  {:<{}} {:<15} {}\n", e.name, width, kind_of(e.traits), e.description);
    if (!with_options) continue;
    for (const OptionDescriptor& d : e.options.all()) {
      out << fmt::format("      {:<22} {:<10} {:<22} {}\n", d.key, format_option_value(d, d.default_value),
                         format_option_range(d), d.range.doc);
    }
  }
}

}  // namespace

nlohmann::json registries_json(const Registries& r) {
  return {{"interval_solvers", registry_json(r.solvers)},
          {"planners", registry_json(r.planners)},
          {"stabilisers", registry_json(r.stabilisers)},
          {"stepping", registry_json(r.stepping)}};
}

int run_list(const ListOptions& o, std::ostream& out) {
  const Registries& r = default_registries();
  if (o.json) {
    out << registries_json(r).dump(2) << '\n';
    return kExitOk;
  }
  print(out, "interval solvers (pedilab solve --planner NAME)", r.solvers, false);
  print(out, o.options ? "planners (pedilab plan --planner NAME --option KEY=VALUE), options: key, default, range, meaning"
                       : "planners (pedilab plan --planner NAME; --options shows their options)",
        r.planners, o.options);
  print(out, o.options ? "stabilisers (pedilab drive --stabiliser NAME --stabiliser-option KEY=VALUE), options: key, "
                         "default, range, meaning"
                       : "stabilisers (pedilab drive --stabiliser NAME; --options shows their options)",
        r.stabilisers, o.options);
  print(out, o.options ? "stepping layers (pedilab drive --mode online --stepping NAME --stepping-option KEY=VALUE), "
                         "options: key, default, range, meaning"
                       : "stepping layers (pedilab drive --mode online --stepping NAME; --options shows their options)",
        r.stepping, o.options);
  return kExitOk;
}

}  // namespace pedilab
