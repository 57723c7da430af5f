#pragma once
// A group of child processes started together and supervised together: if one fails, or
// the launcher is asked to stop, the rest are terminated (SIGTERM, then SIGKILL after a
// grace period), so no orphan is left behind.

#include <chrono>
#include <string>
#include <sys/types.h>
#include <vector>

namespace argus::launch {

struct Child {
  std::string name;
  pid_t pid = -1;
  int exit_code = -1;  // set once reaped; 128 + signal when killed by one
  long max_rss_kb = 0;  // peak resident set size, from the kernel when reaped
};

struct GroupOutcome {
  bool ok = false;
  bool interrupted = false;  // a stop was requested
  std::string failure;       // which child failed and how
  std::vector<std::string> lost;  // expendable children that failed, and how
};

class ProcessGroup {
 public:
  ProcessGroup() = default;
  ~ProcessGroup();  // terminates whatever still runs
  ProcessGroup(const ProcessGroup&) = delete;
  ProcessGroup& operator=(const ProcessGroup&) = delete;

  // Starts `argv[0]` (a path) with `argv`; throws std::runtime_error if it cannot.
  void start(const std::string& name, const std::vector<std::string>& argv);

  // Waits until every child has exited 0 (ok), one fails (the others are terminated), or
  // `stop_requested()` turns true (all are terminated). A child `expendable(name)` says yes
  // to may fail without ending the group: it is listed in `lost`.
  template <typename StopRequested, typename Expendable>
  GroupOutcome wait(StopRequested stop_requested, Expendable expendable) {
    GroupOutcome outcome;
    for (;;) {
      if (stop_requested()) {
        terminate_all();
        return {false, true, "stopped by a signal", outcome.lost};
      }
      for (const auto& [name, how] : reap()) {
        if (expendable(name)) {
          outcome.lost.push_back(name + " " + how);
          continue;
        }
        terminate_all();
        return {false, false, name + " " + how, outcome.lost};
      }
      if (all_done()) {
        outcome.ok = true;
        return outcome;
      }
      pause_briefly();
    }
  }

  void terminate_all(std::chrono::milliseconds grace = std::chrono::milliseconds(3000));
  const std::vector<Child>& children() const { return children_; }

 private:
  // Reaps exited children; returns each newly failed one's name and how it failed.
  std::vector<std::pair<std::string, std::string>> reap();
  bool all_done() const;
  static void pause_briefly();

  std::vector<Child> children_;
};

}  // namespace argus::launch
