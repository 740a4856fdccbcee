#pragma once

#include <string>

namespace aras::runtime {

// Where config/ is: the installation's (/etc/aras) when present, else the source tree this
// binary was built from, so that build-tree binaries run without installing.
std::string config_dir();

}  // namespace aras::runtime
