#pragma once
// One agent executable as a child process for a test that plays its peers over DDS: its log
// goes to a file, and it is killed if the test ends before it exits.

#include <chrono>
#include <csignal>
#include <fcntl.h>
#include <fstream>
#include <spawn.h>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <thread>
#include <vector>

extern char** environ;

namespace argus::dds {

using Clock = std::chrono::steady_clock;

// Starts `args[0]` with `args`, its stdout and stderr in the file `log`; the child's pid, or -1.
inline pid_t spawn_logged(const std::vector<std::string>& args, const std::string& log) {
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  pid_t pid = -1;
  if (posix_spawn(&pid, args[0].c_str(), &actions, nullptr, argv.data(), environ) != 0) pid = -1;
  posix_spawn_file_actions_destroy(&actions);
  return pid;
}

class AgentProcess {
 public:
  // `exe` with --scenario, --system, seed 1, --domain, a 20 s timeout and info logs, plus `extra`.
  AgentProcess(const std::string& exe, const std::string& scenario, const std::string& system, int domain,
               const std::string& log, const std::vector<std::string>& extra = {})
      : log_(log) {
    std::vector<std::string> args{exe, "--scenario", scenario, "--system", system, "--seed", "1", "--domain",
                                  std::to_string(domain), "--timeout", "20", "--log-level", "info"};
    args.insert(args.end(), extra.begin(), extra.end());
    pid_ = spawn_logged(args, log);
  }
  ~AgentProcess() {
    if (pid_ > 0 && !exited_) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
  }
  AgentProcess(const AgentProcess&) = delete;
  AgentProcess& operator=(const AgentProcess&) = delete;

  bool started() const { return pid_ > 0; }
  // Exit status once it has exited within `limit`, or -1.
  int wait_exit(std::chrono::seconds limit) {
    const auto until = Clock::now() + limit;
    while (Clock::now() < until) {
      int status = 0;
      if (waitpid(pid_, &status, WNOHANG) == pid_) {
        exited_ = true;
        return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return -1;
  }
  std::string log() const {
    std::ifstream in(log_);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }

 private:
  std::string log_;
  pid_t pid_ = -1;
  bool exited_ = false;
};

}  // namespace argus::dds
