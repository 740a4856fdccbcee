// DDS-Security for a node's participant: the identity, the permissions and the governance that
// deploy/dds-security makes, added to whichever participant profile the node uses (loopback,
// the vehicle's network), since a Fast DDS XML profile cannot name a different identity for each
// process. With ARAS_DDS_SECURITY=DIR every participant authenticates with the project's CA,
// may publish and subscribe only what its grant in DIR/permissions.p7s says, and encrypts; a
// participant without an identity of that CA is not admitted.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace aras::runtime {

struct SecurityFiles {
  std::string ca;           // the project CA (identity and permissions CA) [path]
  std::string certificate;  // this identity's, signed by it [path]
  std::string private_key;  // [path]
  std::string governance;   // signed (S/MIME) [path]
  std::string permissions;  // signed (S/MIME), a grant for this identity among others [path]
};

// The files of `identity` in `dir` (deploy/dds-security's layout); ConfigError naming the first
// that cannot be read, and `from` (where the directory was given).
SecurityFiles security_files(const std::string& dir, const std::string& identity,
                             const std::string& from);

// The participant properties (name, value) that turn on Fast DDS's builtin authentication
// (PKI-DH), access control (Access-Permissions) and cryptography (AES-GCM-GMAC) with `files`.
std::vector<std::pair<std::string, std::string>> security_properties(const SecurityFiles& files);

}  // namespace aras::runtime
