#include "aras/runtime/security.hpp"

#include <filesystem>

#include "aras/runtime/config.hpp"
#include "aras/runtime/files.hpp"

namespace aras::runtime {

SecurityFiles security_files(const std::string& dir, const std::string& identity,
                             const std::string& from) {
  // Absolute: Fast DDS takes them as file:// URIs.
  const std::string root = std::filesystem::absolute(dir).lexically_normal().string();
  const std::string own = root + "/identities/" + identity;
  SecurityFiles files{root + "/ca.pem", own + "/cert.pem", own + "/key.pem",
                      root + "/governance.p7s", root + "/permissions.p7s"};
  for (const std::string* file :
       {&files.ca, &files.certificate, &files.private_key, &files.governance, &files.permissions}) {
    if (const std::string why = why_unreadable(*file); !why.empty()) {
      throw ConfigError(from + ": " + *file + ": " + why + " (DDS-Security of '" + identity +
                        "', made by deploy/dds-security)");
    }
  }
  return files;
}

std::vector<std::pair<std::string, std::string>> security_properties(const SecurityFiles& files) {
  const std::string pki = "dds.sec.auth.builtin.PKI-DH.";
  const std::string access = "dds.sec.access.builtin.Access-Permissions.";
  return {{"dds.sec.auth.plugin", "builtin.PKI-DH"},
          {pki + "identity_ca", "file://" + files.ca},
          {pki + "identity_certificate", "file://" + files.certificate},
          {pki + "private_key", "file://" + files.private_key},
          {"dds.sec.access.plugin", "builtin.Access-Permissions"},
          {access + "permissions_ca", "file://" + files.ca},
          {access + "governance", "file://" + files.governance},
          {access + "permissions", "file://" + files.permissions},
          {"dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC"}};
}

}  // namespace aras::runtime
