#include "experiments/run/replan_every.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace pedilab {

namespace {

[[noreturn]] void refuse(std::string_view given) {
  throw std::invalid_argument(fmt::format("must be 'boundary' or seconds >= 0 (0: every control tick), got '{}'", given));
}

}  // namespace

std::optional<double> parse_replan_every(std::string_view text) {
  if (text == "boundary") return std::nullopt;
  double value = 0.0;
  const char* end = text.data() + text.size();
  const auto [stop, error] = std::from_chars(text.data(), end, value);
  if (text.empty() || error != std::errc{} || stop != end) refuse(text);
  return checked_replan_every(value);
}

double checked_replan_every(double seconds) {
  if (!std::isfinite(seconds) || !(seconds >= 0.0)) refuse(fmt::format("{}", seconds));
  return seconds;
}

std::vector<std::optional<double>> read_replan_rates(const YamlReader& r, const YAML::Node& node,
                                                     const std::string& path) {
  if (!node.IsSequence() || node.size() == 0) {
    r.fail(node, path, "must be a non-empty list of 'boundary' or seconds >= 0 (0: every control tick)");
  }
  std::vector<std::optional<double>> out;
  for (std::size_t i = 0; i < node.size(); ++i) {
    const std::string item = index_path(path, i);
    std::optional<double> rate;
    try {
      rate = parse_replan_every(r.string(node[i], item));
    } catch (const std::invalid_argument& e) {
      r.fail(node[i], item, e.what());
    }
    if (std::find(out.begin(), out.end(), rate) != out.end()) {
      r.fail(node[i], item, fmt::format("'{}' is named twice", replan_every_label(rate)));
    }
    out.push_back(rate);
  }
  return out;
}

std::string replan_every_label(const std::optional<double>& replan_every) {
  return replan_every ? fmt::format("{}", *replan_every) : std::string("boundary");
}

}  // namespace pedilab
