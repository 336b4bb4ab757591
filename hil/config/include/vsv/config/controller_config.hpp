// Host builder of the firmware's float configuration (vsv_controller_config_t) from the
// parameter files: the design MODEL from the plant file (params/plant/<name>.yaml), gains,
// design uncertainty bounds, boundary layers, estimator bandwidth and reference timing from the
// controller file (params/controller/<name>.yaml, schema params/schema/controller.yaml).
// Nothing is retyped: every number of the result is traced to one key (docs/control-law.md,
// "Parameters").
//
// Errors: vsv::ParamError (file / key problems, from the loader) or vsv::config::ConfigError
// (unknown law, bad tick, a config that vsv_controller_init rejects: the message names the
// firmware field and the parameter key). The result always passes vsv_controller_init.
// Thread safety: pure functions on values.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "vsv/param_file.hpp"
#include "vsv/vsv_controller.h"

namespace vsv::config {

class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// "rc" | "rc-literal" | "smc" | "hti" -> law kind; throws ConfigError naming the text.
vsv_law_kind_t parse_law(const std::string& name);

/// Builds the config of `law` at `tick_s` (1e-4..1e-2 s) from validated plant and controller
/// sets. Runs vsv_controller_init on the result and throws ConfigError if it fails.
vsv_controller_config_t build_controller_config(const vsv::ParamSet& plant,
                                                const vsv::ParamSet& controller,
                                                vsv_law_kind_t law, double tick_s);

/// Same from names or paths: plant (bare name -> <params_dir>/plant/<name>.yaml) and
/// controller (-> <params_dir>/controller/<name>.yaml), with "key=value" overrides of each.
vsv_controller_config_t build_controller_config(const std::string& law, double tick_s,
                                                const std::string& plant_name_or_path,
                                                const std::string& controller_name_or_path,
                                                const std::string& params_dir,
                                                const std::vector<std::string>& plant_overrides = {},
                                                const std::vector<std::string>& controller_overrides = {});

/// Loads <params_dir>/controller/<name>.yaml against the controller schema.
vsv::ParamSet load_controller_params(const std::string& name_or_path, const std::string& params_dir);

}  // namespace vsv::config
