#include "core/planning/options.hpp"

#include <cmath>

#include <fmt/format.h>

namespace pedilab {

OptionError::OptionError(std::string key, const std::string& reason)
    : std::invalid_argument(fmt::format("{}: {}", key, reason)), key_(std::move(key)) {}

namespace {

std::string bound(double v) {
  if (v <= -1e300) return "-inf";
  if (v >= 1e300) return "inf";
  return fmt::format("{}", v);
}

}  // namespace

std::string format_option_range(const OptionDescriptor& d) {
  if (d.kind == OptionKind::Flag) return "true or false";
  std::string r = fmt::format("{}{}, {}]", d.range.lower_open ? "(" : "[", bound(d.range.lower), bound(d.range.upper));
  if (r.back() == ']' && d.range.upper >= 1e300) r.back() = ')';
  if (d.kind == OptionKind::Integer) r = "an integer in " + r;
  if (!d.range.unit.empty()) r += " " + d.range.unit;
  return r;
}

std::string option_value_problem(const OptionDescriptor& d, double value) {
  if (!std::isfinite(value)) return "must be a finite number";
  if (d.kind == OptionKind::Flag) return value == 0.0 || value == 1.0 ? "" : "must be true or false";
  if (d.kind == OptionKind::Integer && value != std::round(value)) return "must be " + format_option_range(d);
  const bool below = d.range.lower_open ? !(value > d.range.lower) : !(value >= d.range.lower);
  if (below || !(value <= d.range.upper)) return fmt::format("{} is outside {}", value, format_option_range(d));
  return "";
}

std::string format_option_value(const OptionDescriptor& d, double value) {
  if (d.kind == OptionKind::Flag) return value != 0.0 ? "true" : "false";
  if (d.kind == OptionKind::Integer) return fmt::format("{}", static_cast<long long>(value));
  return fmt::format("{}", value);
}

std::optional<double> OptionValues::find(std::string_view key) const {
  for (const auto& [k, v] : values_) {
    if (k == key) return v;
  }
  return std::nullopt;
}

double OptionValues::at(std::string_view key) const {
  if (auto v = find(key)) return *v;
  throw OptionError(std::string(key), "no such option");
}

void OptionValues::set(std::string_view key, double value) {
  for (auto& [k, v] : values_) {
    if (k == key) {
      v = value;
      return;
    }
  }
  values_.emplace_back(std::string(key), value);
}

OptionDescriptors::OptionDescriptors(std::vector<OptionDescriptor> descriptors) : descriptors_(std::move(descriptors)) {
  for (const OptionDescriptor& d : descriptors_) {
    const std::string problem = option_value_problem(d, d.default_value);
    if (!problem.empty()) throw std::logic_error(fmt::format("option {}: default {}", d.key, problem));
  }
}

const OptionDescriptor* OptionDescriptors::find(std::string_view key) const {
  for (const OptionDescriptor& d : descriptors_) {
    if (d.key == key) return &d;
  }
  return nullptr;
}

std::vector<std::string> OptionDescriptors::keys() const {
  std::vector<std::string> out;
  for (const OptionDescriptor& d : descriptors_) out.push_back(d.key);
  return out;
}

OptionValues OptionDescriptors::defaults() const {
  std::vector<std::pair<std::string, double>> out;
  for (const OptionDescriptor& d : descriptors_) out.emplace_back(d.key, d.default_value);
  return OptionValues(std::move(out));
}

OptionValues OptionDescriptors::resolve(const OptionValues& overrides) const {
  OptionValues values = defaults();
  for (const auto& [key, value] : overrides.entries()) {
    const OptionDescriptor* d = find(key);
    if (!d) {
      throw OptionError(key, descriptors_.empty()
                                 ? std::string("unknown option (this planner has none)")
                                 : fmt::format("unknown option (known: {})", fmt::join(keys(), ", ")));
    }
    const std::string problem = option_value_problem(*d, value);
    if (!problem.empty()) throw OptionError(key, problem);
    values.set(key, value);
  }
  return values;
}

std::string OptionDescriptors::describe_changes(const OptionValues& values) const {
  std::string out;
  for (const OptionDescriptor& d : descriptors_) {
    const auto v = values.find(d.key);
    if (!v || *v == d.default_value) continue;
    if (!out.empty()) out += ' ';
    out += d.key + "=" + format_option_value(d, *v);
  }
  return out;
}

}  // namespace pedilab
