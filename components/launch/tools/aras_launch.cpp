// aras-launch: starts the processes of a launch file (aras/launch/launch_file.hpp) in order, each
// once the previous is ready (READY=1 on its own NOTIFY_SOCKET, as systemd would read it, or its
// component's aras/health in a state the file names), and
// watches them: when the main process exits the others are stopped and its status is the run's;
// a process that dies first is named with its exit status and the run fails (exit 1); SIGINT or
// SIGTERM stops every process, last started first (SIGTERM, then SIGKILL after stop_timeout).
// At the end one line per process: exit status, CPU time and peak memory.
//   aras-launch FILE [--set NAME=VALUE]... [--bin DIR]... [--log-dir DIR]
//   aras-launch FILE [--set NAME=VALUE]... --systemd DIR [--bindir DIR] [--source PATH]
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/signalfd.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "aras/launch/launch_file.hpp"
#include "aras/launch/systemd_units.hpp"
#include "aras/runtime/cli.hpp"
#include "health_watch.hpp"

namespace {

using namespace aras::launch;
using aras::runtime::UserError;

constexpr const char* kUsage =
    "usage: aras-launch FILE [--set NAME=VALUE]... [--bin DIR]... [--log-dir DIR]\n"
    "       aras-launch FILE [--set NAME=VALUE]... --systemd DIR [--bindir DIR] [--source PATH]\n"
    "Starts FILE's processes in order, each once the previous is ready; ends with the main one.\n"
    "With --systemd, writes one systemd service per process and aras.target instead.";

struct Arguments {
  std::string file;
  std::vector<std::string> sets;
  std::vector<std::string> bins;
  std::string log_dir;
  std::string systemd_dir;  // --systemd: write units here instead of running
  SystemdOptions units;
};

struct Running {
  const ProcessSpec* spec = nullptr;
  pid_t pid = -1;
  int notify_fd = -1;
  bool exited = false;
  int status = 0;
  rusage usage{};
};

std::string resolve(const std::string& command, const std::vector<std::string>& bins) {
  if (command.find('/') != std::string::npos) return command;
  std::vector<std::string> dirs = bins;
  if (const char* path = std::getenv("PATH")) {
    std::string p(path);
    for (std::size_t at = 0; at <= p.size();) {
      const std::size_t colon = std::min(p.find(':', at), p.size());
      dirs.push_back(p.substr(at, colon - at));
      at = colon + 1;
    }
  }
  for (const std::string& dir : dirs) {
    const std::string candidate = (std::filesystem::path(dir) / command).string();
    if (access(candidate.c_str(), X_OK) == 0) return candidate;
  }
  throw UserError(command + ": not found in --bin directories or PATH");
}

// A datagram socket in the abstract namespace for one child's sd_notify ("@..." in its env).
int notify_socket(const std::string& name, std::string& address) {
  address = "@aras-launch-" + std::to_string(getpid()) + "-" + name;
  const int fd = socket(AF_UNIX, SOCK_DGRAM | SOCK_CLOEXEC | SOCK_NONBLOCK, 0);
  sockaddr_un a{};
  a.sun_family = AF_UNIX;
  std::memcpy(a.sun_path + 1, address.data() + 1, address.size() - 1);
  const socklen_t length = static_cast<socklen_t>(offsetof(sockaddr_un, sun_path) + address.size());
  if (fd < 0 || bind(fd, reinterpret_cast<sockaddr*>(&a), length) < 0)
    throw std::runtime_error("notify socket for " + name + ": " + std::strerror(errno));
  return fd;
}

std::string describe_status(int status) {
  if (WIFEXITED(status)) return "exited with status " + std::to_string(WEXITSTATUS(status));
  if (WIFSIGNALED(status))
    return std::string("killed by signal ") + std::to_string(WTERMSIG(status)) + " (" +
           strsignal(WTERMSIG(status)) + ")";
  return "ended";
}

class Launcher {
 public:
  Launcher(const LaunchPlan& plan, const Arguments& args) : plan_(plan), args_(args) {
    sigset_t mask;
    sigemptyset(&mask);
    for (int s : {SIGCHLD, SIGINT, SIGTERM}) sigaddset(&mask, s);
    sigprocmask(SIG_BLOCK, &mask, nullptr);
    signal_fd_ = signalfd(-1, &mask, SFD_CLOEXEC | SFD_NONBLOCK);
    for (const ProcessSpec& spec : plan_.processes) {
      commands_.push_back(resolve(spec.command, args_.bins));
      if (spec.ready == Readiness::kHealth && !health_) health_ = std::make_unique<HealthWatch>();
    }
    if (!args_.log_dir.empty()) std::filesystem::create_directories(args_.log_dir);
  }

  int run() {
    int code = 0;
    for (std::size_t i = 0; i < plan_.processes.size() && code == 0; ++i) code = start(i);
    while (code == 0 && !stopping_) code = watch(-1);
    stop_all();
    summary();
    if (signalled_) return 130;  // as a shell reports an interrupted command
    return main_status_ >= 0 && code == 0 ? main_status_ : code;
  }

 private:
  int start(std::size_t i) {
    const ProcessSpec& spec = plan_.processes[i];
    Running r;
    r.spec = &spec;
    std::string address;
    if (spec.ready == Readiness::kNotify) r.notify_fd = notify_socket(spec.name, address);
    std::vector<std::string> env_strings;
    for (char** e = environ; *e != nullptr; ++e) env_strings.emplace_back(*e);
    std::map<std::string, std::string> env = plan_.environment;
    for (const auto& [k, v] : spec.environment) env[k] = v;
    env["NOTIFY_SOCKET"] = address;
    for (const auto& [k, v] : env) {
      const std::string prefix = k + "=";
      env_strings.erase(
          std::remove_if(env_strings.begin(), env_strings.end(),
                         [&](const std::string& s) { return s.rfind(prefix, 0) == 0; }),
          env_strings.end());
      if (!v.empty()) env_strings.push_back(k + "=" + v);
    }
    const std::string log =
        args_.log_dir.empty() ? "/dev/null" : args_.log_dir + "/" + spec.name + ".log";
    std::vector<char*> argv{const_cast<char*>(commands_[i].c_str())};
    for (const std::string& a : spec.args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    std::vector<char*> envp;
    for (std::string& s : env_strings) envp.push_back(s.data());
    envp.push_back(nullptr);

    r.pid = fork();
    if (r.pid == 0) {
      // Its own process group: a terminal's Ctrl-C reaches the launcher, which stops the set in
      // order; and it dies with the launcher.
      setpgid(0, 0);
      prctl(PR_SET_PDEATHSIG, SIGTERM);
      sigset_t none;
      sigemptyset(&none);
      sigprocmask(SIG_SETMASK, &none, nullptr);
      if (spec.output == Output::kLog) {
        const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
        if (fd >= 0) {
          dup2(fd, STDOUT_FILENO);
          dup2(fd, STDERR_FILENO);
        }
      }
      execve(argv[0], argv.data(), envp.data());
      std::fprintf(stderr, "aras-launch: %s: %s: %s\n", spec.name.c_str(), argv[0],
                   std::strerror(errno));
      _exit(127);
    }
    if (r.pid < 0) throw std::runtime_error(spec.name + ": fork: " + std::strerror(errno));
    running_.push_back(r);
    std::fprintf(stderr, "aras-launch: started %s (pid %d)\n", spec.name.c_str(), r.pid);
    if (spec.ready == Readiness::kStarted) return 0;
    const auto deadline = std::chrono::steady_clock::now() +
                          std::chrono::milliseconds(static_cast<int>(spec.ready_timeout * 1000));
    while (true) {
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
                            deadline - std::chrono::steady_clock::now())
                            .count();
      if (left <= 0) {
        std::fprintf(stderr, "aras-launch: %s not ready within %.1f s%s\n", spec.name.c_str(),
                     spec.ready_timeout,
                     spec.ready == Readiness::kHealth ? health_verdict(spec).c_str()
                                                      : ": no READY=1 on its NOTIFY_SOCKET");
        return 1;
      }
      const int code = watch(static_cast<int>(left), running_.size() - 1);
      if (code != 0 || stopping_) return code;
      if (ready_) {
        ready_ = false;
        return 0;
      }
    }
  }

  // ": its health says DEGRADED (why)" or ": never heard on aras/health", for a timeout.
  std::string health_verdict(const ProcessSpec& spec) const {
    std::string reason;
    const std::string state = health_->state(spec.health_component, &reason);
    if (state.empty()) return ": " + spec.health_component + " never heard on aras/health";
    return ": " + spec.health_component + "'s health says " + state +
           (reason.empty() ? "" : " (" + reason + ")");
  }

  bool healthy(const ProcessSpec& spec) const {
    const std::string state = health_->state(spec.health_component);
    return std::find(spec.ready_states.begin(), spec.ready_states.end(), state) !=
           spec.ready_states.end();
  }

  // Waits up to `timeout_ms` (-1: forever) for a signal or, when `waiting` names a process, its
  // readiness (READY=1, or its health). Non-zero: the run fails with it.
  int watch(int timeout_ms, std::size_t waiting = SIZE_MAX) {
    const ProcessSpec* spec = waiting != SIZE_MAX ? running_[waiting].spec : nullptr;
    const bool by_health = spec != nullptr && spec->ready == Readiness::kHealth;
    if (by_health && healthy(*spec)) {  // a transient-local sample may be there already
      ready_ = true;
      return 0;
    }
    pollfd fds[2] = {{signal_fd_, POLLIN, 0}, {-1, POLLIN, 0}};
    if (spec != nullptr) fds[1].fd = by_health ? health_->fd() : running_[waiting].notify_fd;
    if (poll(fds, spec != nullptr ? 2 : 1, timeout_ms) <= 0) return 0;
    if (by_health && (fds[1].revents & POLLIN)) {
      health_->drain();
      ready_ = healthy(*spec);
    } else if (spec != nullptr && (fds[1].revents & POLLIN)) {
      char message[4096];
      const ssize_t n = recv(fds[1].fd, message, sizeof message - 1, 0);
      if (n > 0) {
        message[n] = '\0';
        if (std::strstr(message, "READY=1") != nullptr) ready_ = true;
      }
    }
    signalfd_siginfo info;
    while (read(signal_fd_, &info, sizeof info) == sizeof info) {
      if (info.ssi_signo == SIGINT || info.ssi_signo == SIGTERM) {
        std::fprintf(stderr, "aras-launch: %s: stopping\n",
                     strsignal(static_cast<int>(info.ssi_signo)));
        stopping_ = signalled_ = true;
      }
    }
    return reap();
  }

  // Collects exited children: the main one ends the run, any other fails it.
  int reap() {
    int code = 0;
    for (Running& r : running_) {
      if (r.exited) continue;
      int status = 0;
      if (wait4(r.pid, &status, WNOHANG, &r.usage) != r.pid) continue;
      r.exited = true;
      r.status = status;
      if (stopping_) continue;
      if (r.spec->main) {
        main_status_ = WIFEXITED(status) ? WEXITSTATUS(status) : 1;
        std::fprintf(stderr, "aras-launch: %s (main) %s\n", r.spec->name.c_str(),
                     describe_status(status).c_str());
        stopping_ = true;
      } else {
        std::fprintf(stderr, "aras-launch: %s %s: stopping the others\n", r.spec->name.c_str(),
                     describe_status(status).c_str());
        code = 1;
      }
    }
    return code;
  }

  void stop_all() {
    stopping_ = true;
    for (auto r = running_.rbegin(); r != running_.rend(); ++r) {
      if (r->exited) continue;
      kill(r->pid, SIGTERM);
      const auto give_up = std::chrono::steady_clock::now() +
                           std::chrono::milliseconds(static_cast<int>(plan_.stop_timeout * 1000));
      while (!r->exited && std::chrono::steady_clock::now() < give_up) {
        watch(20);
      }
      if (!r->exited) {
        std::fprintf(stderr, "aras-launch: %s did not stop within %.1f s: SIGKILL\n",
                     r->spec->name.c_str(), plan_.stop_timeout);
        kill(r->pid, SIGKILL);
        int status = 0;
        wait4(r->pid, &status, 0, &r->usage);
        r->exited = true;
        r->status = status;
      }
    }
  }

  void summary() const {
    std::printf("%-14s %-28s %9s %14s\n", "process", "end", "CPU [s]", "peak RSS [MiB]");
    for (const Running& r : running_) {
      const double cpu =
          static_cast<double>(r.usage.ru_utime.tv_sec + r.usage.ru_stime.tv_sec) +
          1e-6 * static_cast<double>(r.usage.ru_utime.tv_usec + r.usage.ru_stime.tv_usec);
      std::printf("%-14s %-28s %9.2f %14.1f\n", r.spec->name.c_str(),
                  describe_status(r.status).c_str(), cpu,
                  static_cast<double>(r.usage.ru_maxrss) / 1024.0);
    }
    std::fflush(stdout);
  }

  const LaunchPlan& plan_;
  const Arguments& args_;
  std::vector<std::string> commands_;
  std::vector<Running> running_;
  int signal_fd_ = -1;
  bool stopping_ = false;
  bool signalled_ = false;  // SIGINT or SIGTERM stopped the run
  bool ready_ = false;
  int main_status_ = -1;
  std::unique_ptr<HealthWatch> health_;  // only when a process is ready by its health
};

int write_units(const LaunchPlan& plan, const Arguments& args) {
  std::error_code error;
  std::filesystem::create_directories(args.systemd_dir, error);
  if (error) throw UserError("--systemd " + args.systemd_dir + ": " + error.message());
  for (const UnitFile& unit : systemd_units(plan, args.units)) {
    const std::string path = (std::filesystem::path(args.systemd_dir) / unit.name).string();
    std::FILE* file = std::fopen(path.c_str(), "w");
    if (file == nullptr) throw UserError(path + ": " + std::strerror(errno));
    const bool written =
        std::fwrite(unit.text.data(), 1, unit.text.size(), file) == unit.text.size();
    if (std::fclose(file) != 0 || !written) throw std::runtime_error(path + ": write failed");
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  Arguments args;
  const auto app = aras::runtime::make_cli("aras-launch", kUsage);
  app->add_option("file", args.file, "the launch file (config/launch/*.yaml)")->required();
  app->add_option("--set", args.sets, "a variable of the file")->type_name("NAME=VALUE");
  app->add_option("--bin", args.bins, "look for commands here first")->type_name("DIR");
  app->add_option("--log-dir", args.log_dir, "each logged process's output to DIR/NAME.log")
      ->type_name("DIR");
  app->add_option("--systemd", args.systemd_dir,
                  "write the file's systemd units to DIR and exit, instead of running it")
      ->type_name("DIR");
  app->add_option("--bindir", args.units.bindir,
                  "the units' commands are installed here (default /usr/bin)")
      ->type_name("DIR");
  app->add_option("--source", args.units.source, "the launch file as the units name it")
      ->type_name("PATH");
  return aras::runtime::run_cli(*app, argc, argv, [&] {
    std::map<std::string, std::string> overrides;
    for (const std::string& set : args.sets) {
      const auto equals = set.find('=');
      if (equals == std::string::npos || equals == 0)
        throw UserError("--set " + set + ": expected NAME=VALUE");
      overrides[set.substr(0, equals)] = set.substr(equals + 1);
    }
    const LaunchPlan plan = load_launch_file(args.file, overrides);
    if (!args.systemd_dir.empty()) return write_units(plan, args);
    return Launcher(plan, args).run();
  });
}
