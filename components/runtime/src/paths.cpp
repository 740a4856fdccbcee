#include "aras/runtime/paths.hpp"

#include <unistd.h>

#include "aras/runtime/config.hpp"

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

std::string node_config_file(int argc, char** argv, const std::string& default_file) {
  std::string file = config_dir() + "/" + default_file;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--config" && i + 1 < argc) {
      file = argv[++i];
    } else {
      throw ConfigError("unknown argument '" + arg + "' (usage: " + std::string(argv[0]) +
                        " [--config FILE])");
    }
  }
  return file;
}

}  // namespace aras::runtime
