#include "python/json_convert.hpp"

#include <fmt/format.h>

#include "core/config/yaml_reader.hpp"

namespace pedilab::python {

py::object to_python(const nlohmann::json& value) {
  switch (value.type()) {
    case nlohmann::json::value_t::null: return py::none();
    case nlohmann::json::value_t::boolean: return py::bool_(value.get<bool>());
    case nlohmann::json::value_t::number_integer: return py::int_(value.get<std::int64_t>());
    case nlohmann::json::value_t::number_unsigned: return py::int_(value.get<std::uint64_t>());
    case nlohmann::json::value_t::number_float: return py::float_(value.get<double>());
    case nlohmann::json::value_t::string: return py::str(value.get_ref<const std::string&>());
    case nlohmann::json::value_t::array: {
      py::list list;
      for (const auto& item : value) list.append(to_python(item));
      return list;
    }
    case nlohmann::json::value_t::object: {
      py::dict dict;
      for (const auto& item : value.items()) dict[py::str(item.key())] = to_python(item.value());
      return dict;
    }
    default: return py::none();  // binary and discarded values: never in pedilab's documents
  }
}

nlohmann::json to_json(const py::handle& value, const std::string& path) {
  if (value.is_none()) return nullptr;
  if (py::isinstance<py::bool_>(value)) return value.cast<bool>();
  if (py::isinstance<py::int_>(value)) return value.cast<std::int64_t>();
  if (py::isinstance<py::float_>(value)) return value.cast<double>();
  if (py::isinstance<py::str>(value)) return value.cast<std::string>();
  if (py::isinstance<py::dict>(value)) {
    nlohmann::json object = nlohmann::json::object();
    for (const auto& [key, item] : value.cast<py::dict>()) {
      if (!py::isinstance<py::str>(key)) {
        throw ConfigError(fmt::format("{}: keys must be strings, got {}", path, py::repr(key).cast<std::string>()));
      }
      const std::string name = key.cast<std::string>();
      object[name] = to_json(item, path.empty() ? name : path + "." + name);
    }
    return object;
  }
  if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
    nlohmann::json array = nlohmann::json::array();
    std::size_t i = 0;
    for (const auto& item : value) array.push_back(to_json(item, fmt::format("{}[{}]", path, i++)));
    return array;
  }
  if (py::hasattr(value, "tolist")) return to_json(value.attr("tolist")(), path);  // numpy arrays and scalars
  throw ConfigError(fmt::format("{}: cannot be read: {}", path.empty() ? "value" : path,
                                py::repr(py::type::handle_of(value)).cast<std::string>()));
}

}  // namespace pedilab::python
