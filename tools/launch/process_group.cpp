#include "process_group.hpp"

#include <cerrno>
#include <csignal>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <iterator>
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
  Child child;
  child.name = name;
  spawn(std::move(child), argv, false);
}

void ProcessGroup::start_service(const std::string& name, const std::vector<std::string>& argv, const std::string& output) {
  Child child;
  child.name = name;
  child.service = true;
  child.output = output;
  spawn(std::move(child), argv, true);
}

void ProcessGroup::spawn(Child child, const std::vector<std::string>& argv, bool search_path) {
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  if (!child.output.empty()) {
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, child.output.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  }
  pid_t pid = -1;
  const int err = search_path ? posix_spawnp(&pid, argv[0].c_str(), &actions, nullptr, args.data(), environ)
                              : posix_spawn(&pid, argv[0].c_str(), &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (err != 0) throw std::runtime_error("cannot start " + child.name + " (" + argv[0] + "): " + std::strerror(err));
  child.pid = pid;
  children_.push_back(std::move(child));
}

const Child& ProcessGroup::child(const std::string& name) const {
  for (const Child& c : children_)
    if (c.name == name) return c;
  throw std::runtime_error("no child process named " + name);
}

void ProcessGroup::wait_for_output(const std::string& name, const std::string& text, std::chrono::milliseconds timeout) {
  const std::string path = child(name).output;
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  std::string written;
  for (;;) {
    std::ifstream in(path);
    written.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    if (written.find(text) != std::string::npos) return;
    reap();
    if (child(name).exit_code >= 0)
      throw std::runtime_error(name + " exited with status " + std::to_string(child(name).exit_code) +
                               " before it was ready; it wrote: " + written);
    if (std::chrono::steady_clock::now() >= deadline)
      throw std::runtime_error(name + " was not ready after " + std::to_string(timeout.count()) + " ms; it wrote: " + written);
    pause_briefly();
  }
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
    const std::string how = WIFEXITED(status) ? "exited with status " + std::to_string(c.exit_code)
                                              : "was killed by signal " + std::to_string(WTERMSIG(status));
    // A service ends only when it is stopped: ending by itself is a failure, whatever its status.
    if (c.service) failures.emplace_back(c.name, how + " while the agents ran (its output: " + c.output + ")");
    else if (c.exit_code != 0) failures.emplace_back(c.name, how);
  }
  return failures;
}

bool ProcessGroup::all_done() const {
  for (const Child& c : children_)
    if (!c.service && c.exit_code < 0) return false;
  return true;
}

void ProcessGroup::stop_services() {
  const auto grace = std::chrono::milliseconds(3000);
  for (const Child& c : children_)
    if (c.service && c.exit_code < 0) kill(c.pid, SIGTERM);
  const auto deadline = std::chrono::steady_clock::now() + grace;
  const auto services_running = [&] {
    for (const Child& c : children_)
      if (c.service && c.exit_code < 0) return true;
    return false;
  };
  while (services_running() && std::chrono::steady_clock::now() < deadline) {
    for (Child& c : children_) {
      if (!c.service || c.exit_code >= 0) continue;
      int status = 0;
      rusage usage{};
      if (wait4(c.pid, &status, WNOHANG, &usage) != c.pid) continue;
      c.max_rss_kb = usage.ru_maxrss;
      c.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    }
    pause_briefly();
  }
  for (Child& c : children_) {
    if (!c.service || c.exit_code >= 0) continue;
    kill(c.pid, SIGKILL);
    int status = 0;
    rusage usage{};
    wait4(c.pid, &status, 0, &usage);
    c.max_rss_kb = usage.ru_maxrss;
    c.exit_code = 128 + SIGKILL;
  }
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
