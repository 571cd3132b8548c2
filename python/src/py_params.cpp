#include "py_params.hpp"

#include "param_yaml.hpp"

namespace orbitank::python {

YAML::Node ToYaml(py::handle value, const std::string& path) {
  if (value.is_none()) return YAML::Node(YAML::NodeType::Null);
  if (py::isinstance<py::bool_>(value)) return YAML::Node(value.cast<bool>() ? "true" : "false");
  if (py::isinstance<py::dict>(value)) {
    YAML::Node map(YAML::NodeType::Map);
    for (const auto& [k, v] : value.cast<py::dict>()) {
      if (!py::isinstance<py::str>(k))
        throw py::type_error(path + ": keys must be strings, got " +
                             py::repr(k).cast<std::string>());
      const std::string key = k.cast<std::string>();
      map[key] = ToYaml(v, path.empty() ? key : path + "." + key);
    }
    return map;
  }
  if (py::isinstance<py::str>(value)) return YAML::Node(value.cast<std::string>());
  if (py::isinstance<py::array>(value) || py::isinstance<py::list>(value) ||
      py::isinstance<py::tuple>(value)) {
    const py::list items = py::isinstance<py::array>(value)
                               ? py::list(value.attr("tolist")())
                               : py::list(py::reinterpret_borrow<py::object>(value));
    YAML::Node seq(YAML::NodeType::Sequence);
    for (std::size_t i = 0; i < items.size(); ++i)
      seq.push_back(ToYaml(items[i], path + "[" + std::to_string(i) + "]"));
    return seq;
  }
  if (PyIndex_Check(value.ptr()) && !PyFloat_Check(value.ptr()))  // int, numpy integers
    return YAML::Node(
        py::str(py::int_(py::reinterpret_borrow<py::object>(value))).cast<std::string>());
  if (PyFloat_Check(value.ptr()) || py::hasattr(value, "__float__"))
    return YAML::Node(FormatDouble(py::float_(py::reinterpret_borrow<py::object>(value))));
  throw py::type_error(path + ": cannot be given as " +
                       py::str(value.get_type().attr("__name__")).cast<std::string>());
}

void ReadParams(py::handle dict, const std::string& path,
                const std::function<void(ParamVisitor&)>& visit,
                std::map<std::string, std::string>* origins) {
  if (dict.is_none()) return;
  if (!py::isinstance<py::dict>(dict))
    throw py::type_error((path.empty() ? std::string("parameters") : path) +
                         ": expected a dict, got " +
                         py::str(dict.get_type().attr("__name__")).cast<std::string>());
  const Layer layer{kDictSource, ""};
  YamlReader reader(ToYaml(dict, path), path, layer, origins);
  visit(reader);
  reader.CheckUnknown();
}

ParamPath DictPath(const std::string& path, const std::map<std::string, std::string>& origins) {
  return ParamPath(path, [&origins](const std::string& key) {
    const auto it = origins.find(key);
    return it != origins.end() ? it->second : std::string(kDictSource);
  });
}

}  // namespace orbitank::python
