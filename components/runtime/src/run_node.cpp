#include "aras/runtime/run_node.hpp"

namespace aras::runtime {

int run_node(int argc, const char* const* argv, const std::string& program,
             const std::string& default_config,
             const std::function<int(const ConfigNode& config)>& setup) {
  const auto app = make_cli(program, "usage: " + program + " [--config FILE]");
  std::string config_file;
  add_config_option(*app, config_file, default_config);
  return run_cli(*app, argc, argv, [&] { return setup(ConfigNode::load_file(config_file)); });
}

}  // namespace aras::runtime
