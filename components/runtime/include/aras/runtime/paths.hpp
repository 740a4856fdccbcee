#pragma once

#include <string>

namespace aras::runtime {

// Where config/ is: the installation's (/etc/aras) when present, else the source tree this
// binary was built from, so that build-tree binaries run without installing.
std::string config_dir();

// Where the configuration the build generates is (config/dds/aras_topics.xml, from idl/bus.yaml):
// the installation's when present, else the build tree this binary was built in.
std::string generated_config_dir();

}  // namespace aras::runtime
