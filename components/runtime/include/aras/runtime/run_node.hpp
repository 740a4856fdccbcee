// The main() of every node process: `PROGRAM [--config FILE]`, the configuration file loaded and
// validated before the node joins the bus, and the exit codes of every ARAS program (cli.hpp):
// --help: usage on stdout, 0; a UserError (bad flag, ConfigError, MapError, ...): one line
// "PROGRAM: what and where" on stderr, 2; any other std::exception: one line, 1; else what
// `setup` returns, normally node.spin()'s code.
//
//   int main(int argc, char** argv) {
//     return aras::runtime::run_node(argc, argv, "aras-road-node", "road/road.yaml",
//                                    [](const aras::runtime::ConfigNode& config) {
//       const RoadNodeOptions options = load_options(config);  // the node's own sections
//       const auto node_options = aras::runtime::load_node_options(config, "road");
//       config.finish();  // an unknown key is an error before the node starts
//       aras::runtime::Node node(node_options);
//       ...  // advertise, subscribe, every()
//       return node.spin();
//     });
//   }
// A node with flags of its own builds its command line with make_cli() and add_config_option()
// and runs it with run_cli() (aras-gateway does).
#pragma once

#include <functional>
#include <string>

#include "aras/runtime/cli.hpp"
#include "aras/runtime/config.hpp"

namespace aras::runtime {

// `program` names the process in errors and usage; `default_config` is relative to config_dir()
// (e.g. "road/road.yaml"). `setup` gets the loaded file (config.file() is its path).
int run_node(int argc, const char* const* argv, const std::string& program,
             const std::string& default_config,
             const std::function<int(const ConfigNode& config)>& setup);

}  // namespace aras::runtime
