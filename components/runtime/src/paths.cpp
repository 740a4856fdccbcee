#include "aras/runtime/paths.hpp"

#include <filesystem>
#include <system_error>

#include "aras/runtime/files.hpp"

namespace aras::runtime {

std::string install_prefix(const std::string& executable) {
  const std::filesystem::path bin = std::filesystem::path(executable).parent_path();
  return bin.filename() == "bin" ? bin.parent_path().string() : "";
}

std::string installed_config_dir(const std::string& executable) {
  const std::string prefix = install_prefix(executable);
  if (prefix.empty()) return "";
  // GNUInstallDirs' rule, as `cmake --install` applied it: /etc for the /usr prefix.
  return prefix == "/usr" ? "/etc/aras" : prefix + "/etc/aras";
}

std::string this_executable() {
  std::error_code error;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", error);
  return error ? "" : self.string();
}

std::string config_dir() {
  static const std::string installed = installed_config_dir(this_executable());
  if (!installed.empty() && why_unreadable(installed + "/dds/aras_profiles.xml").empty())
    return installed;
  return ARAS_SOURCE_CONFIG_DIR;
}

std::string generated_config_dir() {
  static const std::string installed = installed_config_dir(this_executable());
  if (!installed.empty() && why_unreadable(installed + "/dds/aras_topics.xml").empty())
    return installed;
  return ARAS_GENERATED_CONFIG_DIR;
}

}  // namespace aras::runtime
