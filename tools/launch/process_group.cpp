#include "process_group.hpp"

#include <cerrno>
#include <csignal>
#include <cstring>
#include <spawn.h>
#include <stdexcept>
#include <sys/resource.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

extern char** environ;

namespace argus::launch {

ProcessGroup::~ProcessGroup() { terminate_all(std::chrono::milliseconds(1000)); }

void ProcessGroup::start(const std::string& name, const std::vector<std::string>& argv) {
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = -1;
  if (const int err = posix_spawn(&pid, argv[0].c_str(), nullptr, nullptr, args.data(), environ); err != 0)
    throw std::runtime_error("cannot start " + name + " (" + argv[0] + "): " + std::strerror(err));
  children_.push_back({name, pid, -1});
}

std::vector<std::pair<std::string, std::string>> ProcessGroup::reap() {
  std::vector<std::pair<std::string, std::string>> failures;
  for (Child& c : children_) {
    if (c.exit_code >= 0) continue;
    int status = 0;
    rusage usage{};
    const pid_t r = wait4(c.pid, &status, WNOHANG, &usage);
    if (r != c.pid) continue;
    c.max_rss_kb = usage.ru_maxrss;
    c.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    if (c.exit_code != 0) {
      failures.emplace_back(c.name, WIFEXITED(status) ? "exited with status " + std::to_string(c.exit_code)
                                                      : "was killed by signal " + std::to_string(WTERMSIG(status)));
    }
  }
  return failures;
}

bool ProcessGroup::all_done() const {
  for (const Child& c : children_)
    if (c.exit_code < 0) return false;
  return true;
}

void ProcessGroup::pause_briefly() { std::this_thread::sleep_for(std::chrono::milliseconds(10)); }

void ProcessGroup::terminate_all(std::chrono::milliseconds grace) {
  for (const Child& c : children_)
    if (c.exit_code < 0) kill(c.pid, SIGTERM);
  const auto deadline = std::chrono::steady_clock::now() + grace;
  while (!all_done() && std::chrono::steady_clock::now() < deadline) {
    reap();
    pause_briefly();
  }
  for (Child& c : children_) {
    if (c.exit_code >= 0) continue;
    kill(c.pid, SIGKILL);
    int status = 0;
    waitpid(c.pid, &status, 0);
    c.exit_code = 128 + SIGKILL;
  }
}

}  // namespace argus::launch
