#pragma once
// Typed planner options, declared once per planner as a schema over its options struct. The
// schema gives every knob a key, a default (the struct's own initialiser), a unit, an admissible
// range and one line of documentation; the registry keeps its type-erased descriptors, so option
// files, command lines, experiment variations and tuning studies read, check and vary any
// planner's options the same way, and the planner receives its own typed struct.
//
//   struct MyOptions { double margin = 0.005; int horizon = 16; };
//   OptionsSchema<MyOptions> schema;
//   schema.real("margin", &MyOptions::margin, {.lower = 0.0, .upper = 0.05, .unit = "m",
//                                              .doc = "kept from every sole edge"})
//         .integer("horizon", &MyOptions::horizon, {.lower = 1, .upper = 64, .doc = "steps"});

#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

namespace pedilab {

enum class OptionKind { Real, Integer, Flag };

struct OptionRange {
  double lower = -1e300;
  double upper = 1e300;
  bool lower_open = false;  // lower itself is not admissible (e.g. "> 0")
  std::string unit;         // "" for dimensionless
  std::string doc;
  bool log_scale = false;   // tuning samples it log-uniformly (it spans decades)
};

struct OptionDescriptor {
  std::string key;
  OptionKind kind = OptionKind::Real;
  double default_value = 0.0;
  OptionRange range;
};

// A bad option: unknown key or value outside its range. key() names the option.
class OptionError : public std::invalid_argument {
 public:
  OptionError(std::string key, const std::string& reason);
  const std::string& key() const { return key_; }

 private:
  std::string key_;
};

// Why `value` is not admissible for `d` ("" if it is): range, integrality, 0/1 for flags.
std::string option_value_problem(const OptionDescriptor& d, double value);
// "0.005 m", "16", "true": a value as written in the report and in option files.
std::string format_option_value(const OptionDescriptor& d, double value);
// "[0, 0.05] m", "(0, inf)" ...
std::string format_option_range(const OptionDescriptor& d);

// Values for every option of one planner, in its schema's order.
class OptionValues {
 public:
  OptionValues() = default;
  explicit OptionValues(std::vector<std::pair<std::string, double>> values) : values_(std::move(values)) {}

  std::optional<double> find(std::string_view key) const;
  double at(std::string_view key) const;  // throws OptionError if absent
  void set(std::string_view key, double value);  // replaces or appends
  const std::vector<std::pair<std::string, double>>& entries() const { return values_; }
  bool empty() const { return values_.empty(); }
  bool operator==(const OptionValues&) const = default;

 private:
  std::vector<std::pair<std::string, double>> values_;
};

// The descriptors of one planner's options (type-erased schema).
class OptionDescriptors {
 public:
  OptionDescriptors() = default;
  explicit OptionDescriptors(std::vector<OptionDescriptor> descriptors);

  const std::vector<OptionDescriptor>& all() const { return descriptors_; }
  const OptionDescriptor* find(std::string_view key) const;
  std::vector<std::string> keys() const;
  OptionValues defaults() const;
  // The defaults with `overrides` applied, each checked: throws OptionError for an unknown key
  // (naming the known ones) or a value out of range.
  OptionValues resolve(const OptionValues& overrides) const;
  // "key=value" pairs of `values` that differ from the defaults, space-separated ("" if none).
  std::string describe_changes(const OptionValues& values) const;

 private:
  std::vector<OptionDescriptor> descriptors_;
};

template <class Options>
class OptionsSchema {
 public:
  using Setter = std::function<void(Options&, double)>;
  using Getter = std::function<double(const Options&)>;

  // A real-valued option, by member pointer or by an accessor returning a reference.
  template <class Access>
  OptionsSchema& real(std::string key, Access access, OptionRange range) {
    return add<double>(std::move(key), OptionKind::Real, access, std::move(range));
  }
  template <class Access>
  OptionsSchema& integer(std::string key, Access access, OptionRange range) {
    return add<int>(std::move(key), OptionKind::Integer, access, std::move(range));
  }
  template <class Access>
  OptionsSchema& flag(std::string key, Access access, std::string doc) {
    OptionRange range{.lower = 0.0, .upper = 1.0, .unit = "", .doc = std::move(doc)};
    return add<bool>(std::move(key), OptionKind::Flag, access, std::move(range));
  }

  OptionDescriptors descriptors() const { return OptionDescriptors(descriptors_); }

  // The typed options for `values` (resolved: every key of this schema present and checked).
  Options build(const OptionValues& values) const {
    Options options{};
    for (std::size_t i = 0; i < descriptors_.size(); ++i) setters_[i](options, values.at(descriptors_[i].key));
    return options;
  }
  // The values of a typed options struct.
  OptionValues values_of(const Options& options) const {
    std::vector<std::pair<std::string, double>> out;
    for (std::size_t i = 0; i < descriptors_.size(); ++i) out.emplace_back(descriptors_[i].key, getters_[i](options));
    return OptionValues(std::move(out));
  }

 private:
  template <class T, class Access>
  OptionsSchema& add(std::string key, OptionKind kind, Access access, OptionRange range) {
    const auto ref = [access](Options& o) -> T& {
      if constexpr (std::is_member_object_pointer_v<Access>) {
        return o.*access;
      } else {
        return access(o);
      }
    };
    Options defaults{};
    descriptors_.push_back({std::move(key), kind, static_cast<double>(ref(defaults)), std::move(range)});
    setters_.push_back([ref](Options& o, double v) {
      if constexpr (std::is_same_v<T, bool>) {
        ref(o) = v != 0.0;
      } else {
        ref(o) = static_cast<T>(v);
      }
    });
    getters_.push_back([ref](const Options& o) { return static_cast<double>(ref(const_cast<Options&>(o))); });
    return *this;
  }

  std::vector<OptionDescriptor> descriptors_;
  std::vector<Setter> setters_;
  std::vector<Getter> getters_;
};

}  // namespace pedilab
