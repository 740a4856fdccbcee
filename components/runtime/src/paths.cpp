#include "aras/runtime/paths.hpp"

#include <unistd.h>

namespace aras::runtime {

std::string config_dir() {
  const std::string installed = ARAS_INSTALLED_CONFIG_DIR;
  if (access((installed + "/dds/aras_profiles.xml").c_str(), R_OK) == 0) return installed;
  return ARAS_SOURCE_CONFIG_DIR;
}

std::string generated_config_dir() {
  const std::string installed = ARAS_INSTALLED_CONFIG_DIR;
  if (access((installed + "/dds/aras_topics.xml").c_str(), R_OK) == 0) return installed;
  return ARAS_GENERATED_CONFIG_DIR;
}

}  // namespace aras::runtime
