#pragma once
// Fall rates as statistics: the Wilson score interval of a binomial proportion, and the exact
// McNemar test of two planners on the same (paired) trials, and Holm's correction for a family of them.

#include <utility>
#include <vector>

namespace pedilab {

// Wilson's 95 % (z = 1.96) score interval for `successes` of `trials`; {0, 1} for no trials.
std::pair<double, double> wilson_interval(int successes, int trials, double z = 1.959963984540054);

// Two-sided exact McNemar p-value: `a_only` trials where only the first fell, `b_only` where only
// the second did (the concordant pairs carry no information). 1 when there is no discordant pair.
double mcnemar_exact_p(int a_only, int b_only);

// Holm's step-down adjustment of a family of p-values (Holm 1979): each p-value such that
// rejecting where the adjusted one is below alpha keeps the family-wise error at most alpha, for
// any dependence between the tests. In the input's order.
std::vector<double> holm_adjusted(const std::vector<double>& p);

}  // namespace pedilab
