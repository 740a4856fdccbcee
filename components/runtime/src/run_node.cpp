#include "aras/runtime/run_node.hpp"

#include <pthread.h>
#include <signal.h>

#include <string>
#include <vector>

namespace aras::runtime {

int run_node(int argc, const char* const* argv, const std::string& program,
             const std::string& default_config,
             const std::function<int(const ConfigNode& config)>& setup) {
  const auto app = make_cli(program, "usage: " + program + " [--config FILE] [--set KEY=VALUE]...");
  std::string config_file;
  std::vector<std::string> sets;
  add_config_option(*app, config_file, default_config);
  app->add_option("--set", sets, "replace a value of the file (KEY: section.key)")
      ->type_name("KEY=VALUE");
  return run_cli(*app, argc, argv, [&] {
    // Before the component's own setup, which may start threads (a solver's thread pool): they
    // must inherit the mask so that only the node's signal thread takes SIGINT and SIGTERM.
    sigset_t signals;
    sigemptyset(&signals);
    sigaddset(&signals, SIGINT);
    sigaddset(&signals, SIGTERM);
    pthread_sigmask(SIG_BLOCK, &signals, nullptr);
    const ConfigNode config = ConfigNode::load_file(config_file);
    for (const std::string& set : sets) config.set(set);
    return setup(config);
  });
}

}  // namespace aras::runtime
