#pragma once

#include <string>

namespace aras::runtime {

// Where config/ is: the installation's when this binary runs installed (PREFIX/bin/NAME finds
// PREFIX/etc/aras, /usr/bin/NAME /etc/aras, wherever `cmake --install` put the tree), else the
// source tree this binary was built from, so that build-tree binaries run without installing.
std::string config_dir();

// Where the configuration the build generates is (config/dds/aras_topics.xml, from idl/bus.yaml):
// the installation's when installed, else the build tree this binary was built in.
std::string generated_config_dir();

// The prefix an installed `executable` (a path PREFIX/bin/NAME) was installed to, and its
// configuration directory; "" for both when it is not in a bin directory (a build tree).
std::string install_prefix(const std::string& executable);
std::string installed_config_dir(const std::string& executable);

// This process's executable, from /proc/self/exe ("" when unreadable).
std::string this_executable();

}  // namespace aras::runtime
