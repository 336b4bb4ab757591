// TEMPORARY until hil/config (vsv_controller_config) lands: no controller configuration.
#include "controller_setup.hpp"

namespace vsv::sil {

vsv_controller_config_t build_controller_config(const std::string&, std::int64_t, const std::string&,
                                                const std::string&, const std::vector<std::string>&,
                                                const std::vector<std::string>&) {
  throw SilError("controller configuration builder (hil/config) not available in this build");
}

}  // namespace vsv::sil
