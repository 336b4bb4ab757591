// Parameter-file loader (see include/vsv/param_file.hpp). yaml-cpp parses; this file validates.
#include "vsv/param_file.hpp"

#include <yaml-cpp/yaml.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>

namespace vsv {
namespace {

YAML::Node load_yaml(const std::string& path) {
  std::ifstream probe(path);
  if (!probe) throw ParamError(path + ": cannot open parameter file");
  try {
    return YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw ParamError(path + ": not valid YAML: " + e.what());
  }
}

std::string scalar_string(const YAML::Node& n, const std::string& path, const std::string& key) {
  if (!n || !n.IsScalar()) throw ParamError(path + ": key '" + key + "': expected a scalar");
  return n.as<std::string>();
}

// Strict number parse: the whole text must be a finite number.
bool parse_double(const std::string& text, double* out) {
  if (text.empty()) return false;
  const char* s = text.c_str();
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(s, &end);
  if (end == s || *end != '\0' || errno == ERANGE) return false;
  *out = v;
  return true;
}

double number(const YAML::Node& n, const std::string& path, const std::string& key) {
  const std::string text = scalar_string(n, path, key);
  double v = 0.0;
  if (!parse_double(text, &v)) {
    throw ParamError(path + ": key '" + key + "': '" + text + "' is not a number");
  }
  if (!std::isfinite(v)) throw ParamError(path + ": key '" + key + "': value is not finite");
  return v;
}

std::string fmt(double v) {
  std::ostringstream os;
  os.precision(10);
  os << v;
  return os.str();
}

}  // namespace

ParamSchema ParamSchema::load(const std::string& path) {
  const YAML::Node root = load_yaml(path);
  ParamSchema s;
  s.path_ = path;
  if (!root.IsMap()) throw ParamError(path + ": schema file must be a mapping");
  s.kind_ = scalar_string(root["schema"], path, "schema");
  const YAML::Node params = root["parameters"];
  if (!params || !params.IsMap()) throw ParamError(path + ": key 'parameters': expected a mapping");
  for (const auto& kv : params) {
    const std::string key = kv.first.as<std::string>();
    const YAML::Node& e = kv.second;
    if (!e.IsMap()) throw ParamError(path + ": key '" + key + "': expected {unit, min, max, description}");
    ParamSpec spec;
    spec.unit = scalar_string(e["unit"], path, key + ".unit");
    spec.min = number(e["min"], path, key + ".min");
    spec.max = number(e["max"], path, key + ".max");
    spec.description = scalar_string(e["description"], path, key + ".description");
    if (!(spec.min <= spec.max)) throw ParamError(path + ": key '" + key + "': min > max");
    if (s.specs_.count(key)) throw ParamError(path + ": key '" + key + "': declared twice");
    s.keys_.push_back(key);
    s.specs_.emplace(key, spec);
  }
  return s;
}

const ParamSpec& ParamSchema::spec(const std::string& key) const {
  auto it = specs_.find(key);
  if (it == specs_.end()) throw ParamError(path_ + ": unknown key '" + key + "' (schema '" + kind_ + "')");
  return it->second;
}

ParamSet ParamSet::load(const std::string& path, const ParamSchema& schema) {
  const YAML::Node root = load_yaml(path);
  if (!root.IsMap()) throw ParamError(path + ": parameter file must be a mapping");
  ParamSet p;
  p.path_ = path;
  p.schema_ = schema;
  const std::string kind = scalar_string(root["schema"], path, "schema");
  if (kind != schema.kind()) {
    throw ParamError(path + ": key 'schema': is '" + kind + "', expected '" + schema.kind() + "'");
  }
  p.name_ = scalar_string(root["name"], path, "name");
  p.description_ = root["description"] ? scalar_string(root["description"], path, "description") : "";
  const YAML::Node values = root["values"];
  if (!values || !values.IsMap()) throw ParamError(path + ": key 'values': expected a mapping");
  std::set<std::string> seen;
  for (const auto& kv : values) {
    const std::string key = kv.first.as<std::string>();
    if (!schema.has(key)) {
      throw ParamError(path + ": key '" + key + "': unknown in schema '" + schema.kind() + "'");
    }
    if (!seen.insert(key).second) throw ParamError(path + ": key '" + key + "': given twice");
    const double v = number(kv.second, path, key);
    p.check(key, v, path);
    p.values_[key] = v;
  }
  for (const auto& key : schema.keys()) {
    if (!seen.count(key)) throw ParamError(path + ": key '" + key + "': missing");
  }
  return p;
}

void ParamSet::check(const std::string& key, double value, const std::string& where) const {
  const ParamSpec& s = schema_.spec(key);
  if (!std::isfinite(value)) throw ParamError(where + ": key '" + key + "': value is not finite");
  if (value < s.min || value > s.max) {
    throw ParamError(where + ": key '" + key + "': " + fmt(value) + " " + s.unit +
                     " is outside [" + fmt(s.min) + ", " + fmt(s.max) + "]");
  }
}

double ParamSet::get(const std::string& key) const {
  auto it = values_.find(key);
  if (it == values_.end()) {
    throw ParamError(path_ + ": unknown key '" + key + "' (schema '" + schema_.kind() + "')");
  }
  return it->second;
}

void ParamSet::set(const std::string& key, double value) {
  if (!schema_.has(key)) {
    throw ParamError("--set: key '" + key + "': unknown in schema '" + schema_.kind() + "'");
  }
  check(key, value, "--set");
  values_[key] = value;
}

void ParamSet::set_from_string(const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw ParamError("--set: '" + assignment + "' is not of the form key=value");
  }
  const std::string key = assignment.substr(0, eq);
  double v = 0.0;
  if (!parse_double(assignment.substr(eq + 1), &v)) {
    throw ParamError("--set: key '" + key + "': '" + assignment.substr(eq + 1) + "' is not a number");
  }
  set(key, v);
}

std::string resolve_param_file(const std::string& name_or_path, const std::string& params_dir,
                               const std::string& kind) {
  if (std::ifstream(name_or_path)) return name_or_path;
  const std::string candidate = params_dir + "/" + kind + "/" + name_or_path + ".yaml";
  if (std::ifstream(candidate)) return candidate;
  throw ParamError("no " + kind + " parameter file '" + name_or_path + "' (looked for " +
                   name_or_path + " and " + candidate + ")");
}

}  // namespace vsv
