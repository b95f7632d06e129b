#include "experiments/run/trials/ensemble_spec.hpp"

namespace pedilab {

EnsembleSpec read_ensemble(const YamlReader& r, const YAML::Node& node) {
  const std::string p = "ensemble";
  r.expect_map(node, p, {"trials", "seed", "estimator", "push", "perturb"});
  EnsembleSpec s;
  const YAML::Node trials = r.required(node, p, "trials");
  s.trials = r.integer(trials, p + ".trials");
  // One trial has no spread: an interval needs two.
  if (s.trials < 2 || s.trials > 100000) r.fail(trials, p + ".trials", "must be within [2, 100000]");
  read_trial_distribution(r, node, p, s);
  return s;
}

}  // namespace pedilab
