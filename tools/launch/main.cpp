// argus-launch: the whole local cluster of a run as separate processes over DDS, one system
// after another: argus-world, argus-tracker, argus-coordinator (heuristic and non-dispatching
// systems) or argus-referee and argus-judge (systems dispatched by agents), one argus-sensor
// per sensor, and argus-fusion; with --discovery-server, first the Fast DDS discovery server
// the profile's participants are clients of. Writes the same result files as argus-sim.
// Which agents a run has comes from argus::cluster_topology; --print-commands prints their
// command lines and --print-compose the same run as a docker-compose file.

#include "argus/app/cli.hpp"
#include "argus/app/cluster_topology.hpp"
#include "process_group.hpp"

#include "argus/dds/node.hpp"

#include "argus/core/yaml_field.hpp"
#include "argus/learn/policy.hpp"
#include "argus/sim/output.hpp"

#include "argus/app/exit_status.hpp"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <thread>
#include <unistd.h>

namespace {

namespace fs = std::filesystem;
std::atomic<bool> g_stop{false};

struct LaunchFlags {
  std::string scenario;
  std::string out;
  std::vector<std::string> systems;
  std::optional<std::uint64_t> seed;
  std::string clock = "lockstep";
  int domain = 0;
  std::string profile;
  std::string log_level = "info";
  double timeout_s = 60.0;
  std::string bin_dir;
  std::string policy;
  bool print_commands = false;
  bool print_compose = false;
  std::string compose_root = "..";  // the repository root seen from the compose file's directory
  bool discovery_server = false;
  std::string discovery_server_exe = "fast-discovery-server";
  std::optional<int> restarts;  // per agent; default: kDefaultRealTimeRestarts in real time, none in lockstep
  std::string security;          // deploy/security/make-keys.sh's directory, or empty
  bool record = false;  // argus-record beside the agents, into OUT/<system>/run.mcap
  argus::ScenarioLimits limits;  // passed on to every agent
};

// With DDS-Security, agents started together sometimes never finish authenticating one pair
// of them (Fast DDS 2.9.1: the handshake stalls with nothing logged; docs/security.md, "Known
// problem"); started a second apart they always did.
constexpr auto kSecuredStartSpacing = std::chrono::seconds(1);

// Restarts each agent gets by default in real time, where a run goes on while an agent is away.
// In lockstep a round waits for every agent, so a restart is asked for explicitly.
constexpr int kDefaultRealTimeRestarts = 3;

int restarts_per_agent(const LaunchFlags& f) {
  return f.restarts.value_or(f.clock == "realtime" ? kDefaultRealTimeRestarts : 0);
}

// The discovery server's command line for the one server `profile` names: the id its GUID
// prefix stands for, the address and the port its clients reach it at. Throws ArgusError (bad
// input) when the profile names none, several, or one no `fast-discovery-server -i` can be.
struct ServerCommand {
  argus::dds::DiscoveryServer server;
  std::vector<std::string> argv;
};
ServerCommand discovery_server_command(const LaunchFlags& f) {
  if (f.profile.empty())
    throw argus::ScenarioError("--discovery-server needs --profile, a profile whose participants are clients of the "
                               "server (deploy/dds/discovery-server.xml)");
  const auto servers = argus::dds::discovery_servers_of(f.profile);
  if (servers.size() != 1)
    throw argus::ScenarioError(f.profile + ": --discovery-server needs a profile whose participant 'argus' is the CLIENT "
                               "of exactly one discovery server (it names " + std::to_string(servers.size()) + ")");
  const argus::dds::DiscoveryServer& s = servers.front();
  if (s.id < 0)
    throw argus::ScenarioError(f.profile + ": the discovery server's GUID prefix " + s.guid_prefix +
                               " is not 44.53.<id>.5f.45.50.52.4f.53.49.4d.41, the form fast-discovery-server -i <id> gives");
  if (s.address.empty() || s.port <= 0)
    throw argus::ScenarioError(f.profile + ": the discovery server has no UDPv4 address and port");
  return {s, {f.discovery_server_exe, "-i", std::to_string(s.id), "-l", s.address, "-p", std::to_string(s.port)}};
}

// The agents: beside this executable when installed (every executable in bin/), else in
// ../agents beside a build tree's tools/ directory.
std::string default_bin_dir() {
  const fs::path here = fs::canonical("/proc/self/exe").parent_path();
  if (fs::exists(here / "argus-world")) return here.string();
  return (here.parent_path() / "agents").string();
}

// The flags every agent of `system`'s run shares, from the launcher's own.
argus::RunFlags run_flags(const LaunchFlags& f, const std::string& system, std::uint64_t seed) {
  return {f.scenario, system,    seed,     f.domain,   f.log_level,   f.timeout_s,
          f.clock,    f.profile, f.policy, f.security, f.limits.scale};
}

struct AgentCommand {
  std::string role;  // world, tracker, coordinator, sensor, referee, judge, fusion; record
  std::string name;  // for messages
  std::vector<std::string> argv;
  std::string stdout_file;  // where its stdout goes; empty: the launcher's
};

// argus-record: in --bin-dir when it holds one (the agents' build), else beside this executable
// (tools/ in a build tree, bin/ installed), else in `bin`.
std::string recorder_path(const LaunchFlags& f, const std::string& bin) {
  if (!f.bin_dir.empty() && fs::exists(fs::path(f.bin_dir) / "argus-record")) return f.bin_dir + "/argus-record";
  const fs::path here = fs::canonical("/proc/self/exe").parent_path() / "argus-record";
  return fs::exists(here) ? here.string() : bin + "/argus-record";
}

// Where --record's recorder writes while the run goes on: not OUT/<system>, which the world
// replaces whole when it writes its results (nothing half-written there).
fs::path recording_staging(const LaunchFlags& f, const std::string& system) {
  return fs::path(f.out) / (".recording-" + system);
}

// --record: argus-record for exactly this run (docs/recording.md, "Recording a whole run"); it
// ends with the run. Started by the launcher it writes into the staging directory, its summary
// line into record.json there; printed (--print-commands), for someone to start by hand, it
// writes OUT/<system>.mcap, beside the system's results, and prints its summary.
AgentCommand recorder_of(const LaunchFlags& f, const std::string& bin, const std::string& system, std::uint64_t seed) {
  const fs::path dir = recording_staging(f, system);
  const fs::path file = f.print_commands ? fs::path(f.out) / (system + ".mcap") : dir / "run.mcap";
  std::vector<std::string> argv = {recorder_path(f, bin),
                                   "--domain",
                                   std::to_string(f.domain),
                                   "--out",
                                   file.string(),
                                   "--until-finished",
                                   "--scenario",
                                   f.scenario,
                                   "--system",
                                   system,
                                   "--seed",
                                   std::to_string(seed),
                                   "--log-level",
                                   f.log_level};
  if (!f.profile.empty()) argv.insert(argv.end(), {"--profile", f.profile});
  return {"record", "argus-record", argv, f.print_commands ? "" : (dir / "record.json").string()};
}

// The processes of one system's run (argus::cluster_topology), their executables in `bin`;
// with --record the recorder first, and the world waits for it to be ready.
std::vector<AgentCommand> cluster_of(const argus::Scenario& scenario, const LaunchFlags& f, const std::string& bin,
                                     const std::string& system, std::uint64_t seed) {
  const argus::RunFlags run = run_flags(f, system, seed);
  std::vector<AgentCommand> out;
  if (f.record) out.push_back(recorder_of(f, bin, system, seed));
  for (const argus::ClusterAgent& agent : argus::cluster_topology(scenario, scenario.system(system), f.out)) {
    out.push_back({agent.role, agent.label(), argus::agent_command(agent, run, bin + "/" + agent.executable), ""});
    if (f.record && agent.role == "world")
      out.back().argv.insert(out.back().argv.end(), {"--wait-for-agent", "record"});
  }
  return out;
}

// The recorder's summary line, naming the file where it now is; nothing when the recorder
// printed none (it was killed).
void move_summary(const fs::path& from, const fs::path& to, const fs::path& recording) {
  std::ifstream in(from);
  nlohmann::ordered_json summary = nlohmann::ordered_json::parse(in, nullptr, false);
  if (summary.is_discarded() || !summary.is_object()) return;
  summary["file"] = recording.string();
  std::ofstream(to) << summary.dump() << "\n";
}

// After the run, whatever its outcome: the recording and its summary into OUT/<system>, beside
// the results. A recorder that did not finish left no run.mcap (only its .part, removed here).
// A failure here is logged: the run's own outcome is what the launcher reports.
void keep_recording(const LaunchFlags& f, const std::string& system, spdlog::logger& log) {
  const fs::path staging = recording_staging(f, system);
  if (!f.record || !fs::exists(staging)) return;
  const fs::path dir = fs::path(f.out) / system;
  try {
    fs::create_directories(dir);
    if (fs::exists(staging / "run.mcap")) fs::rename(staging / "run.mcap", dir / "run.mcap");
    move_summary(staging / "record.json", dir / "record.json", dir / "run.mcap");
    fs::remove_all(staging);
  } catch (const fs::filesystem_error& e) {
    log.error("{}: the recording stays in {}: {}", system, staging.string(), e.what());
    return;
  }
  if (fs::exists(dir / "run.mcap")) log.info("{}: the run's traffic is in {}", system, (dir / "run.mcap").string());
}

// What --record cannot go with, as bad input.
void check_record_flags(const LaunchFlags& f) {
  if (!f.record) return;
  if (!f.security.empty())
    throw argus::ScenarioError("--record with --security: argus-record has no DDS-Security identity of its own, so "
                               "the secured agents would never match it; record an unsecured run");
  if (f.print_compose)
    throw argus::ScenarioError("--record with --print-compose: the compose files start the agents only; start "
                               "argus-record on the host (docs/recording.md)");
}

// --print-compose: the run of the one system asked for as a docker-compose file on stdout.
// Throws ScenarioError (bad input) for what a compose file cannot hold.
void print_compose(const argus::Scenario& scenario, const LaunchFlags& f, std::uint64_t seed) {
  if (f.systems.size() != 1)
    throw argus::ScenarioError("--print-compose writes the run of one system: give exactly one --system (" +
                               std::to_string(f.systems.size()) + " given)");
  if (f.discovery_server)
    throw argus::ScenarioError(
        "--print-compose cannot start a discovery server: the image has no fast-discovery-server; "
        "leave out --discovery-server or start the server on the host");
  const argus::ComposeOptions options{f.compose_root, "argus:latest", "/argus", restarts_per_agent(f)};
  std::printf("%s", argus::compose_file(scenario, run_flags(f, f.systems.front(), seed), f.out, options).c_str());
}

// Each agent's exit status and peak resident memory, beside the result files; the discovery
// server's, with where it listened, in discovery-server.json.
void write_agent_report(const fs::path& dir, const std::vector<argus::launch::Child>& children,
                        const std::optional<ServerCommand>& server) {
  fs::create_directories(dir);
  nlohmann::ordered_json agents = nlohmann::json::array();
  for (const auto& c : children) {
    if (c.service) continue;
    nlohmann::ordered_json restarts = nlohmann::json::array();
    for (const auto& r : c.restarts) restarts.push_back({{"at_s", r.at_s}, {"after", r.how}});
    agents.push_back({{"agent", c.name}, {"exit", c.exit_code}, {"max_rss_kb", c.max_rss_kb}, {"restarts", restarts}});
  }
  std::ofstream(dir / "agents.json") << agents.dump(2) << "\n";
  for (const auto& c : children) {
    if (!c.service || !server) continue;
    const nlohmann::ordered_json j{{"process", c.name}, {"guid_prefix", server->server.guid_prefix},
                                   {"id", server->server.id}, {"address", server->server.address},
                                   {"port", server->server.port}, {"exit", c.exit_code}, {"max_rss_kb", c.max_rss_kb}};
    std::ofstream(dir / "discovery-server.json") << j.dump(2) << "\n";
  }
}

void print_table(const fs::path& out, const std::vector<std::string>& systems) {
  std::vector<argus::SummaryRow> rows;
  for (const std::string& s : systems) rows.push_back(argus::read_summary(out / s / "summary.json"));
  std::printf("%s", argus::summary_table(rows).c_str());
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"argus-launch: run the systems of a scenario as a local cluster of DDS agents (one process each).\n"
               "Example: argus-launch --scenario deploy/scenarios/naish2001-straight.yaml --out runs/cluster --domain 7"};
  argus::standard_cli(app);
  LaunchFlags f;
  argus::add_scenario_flag(app, f.scenario);
  app.add_option("--out", f.out, "Output directory; one sub-directory per system")->required();
  app.add_option("--system", f.systems, "Run only this system (repeatable); default: every system");
  argus::add_seed_flag(app, f.seed, "Random seed; default: the scenario's");
  app.add_option("--clock", f.clock,
                 "lockstep: simulated time, each round waits for its decision (results equal argus-sim's); "
                 "realtime: wall clock, late proposals are left out and a lost sensor agent does not stop the run")
      ->check(CLI::IsMember({"lockstep", "realtime"}));
  argus::add_domain_flag(app, f.domain, "use a different one per concurrent run");
  argus::add_profile_flag(app, f.profile);
  argus::add_log_level_flag(app, f.log_level);
  app.add_option("--timeout", f.timeout_s, "Seconds an agent waits for a peer, at start-up and per round")->check(CLI::PositiveNumber);
  app.add_option("--bin-dir", f.bin_dir, "Directory holding the agent executables (argus-world, argus-tracker, ...)");
  app.add_option("--policy", f.policy, "Learned policy file (argus-train) for systems with positioning: rl, passed to every agent")
      ->check(CLI::ExistingFile);
  app.add_flag("--print-commands", f.print_commands,
               "Print each agent's role and command line (one per line) instead of running them");
  app.add_flag("--print-compose", f.print_compose,
               "Print the run of the one --system as a docker-compose file (one service per agent, the flags "
               "--print-commands prints, image argus:latest from deploy/Dockerfile) instead of running it; "
               "deploy/compose/make-compose.sh writes the shipped ones")
      ->excludes("--print-commands");
  app.add_option("--compose-root", f.compose_root,
                 "With --print-compose: the repository root as seen from the directory the compose file goes to "
                 "(its build context and the world's --out volume); \"..\" for deploy/, \"../..\" for deploy/compose/");
  app.add_flag("--discovery-server", f.discovery_server,
               "Start the Fast DDS discovery server that --profile's participants are clients of (its id, address "
               "and port from the profile, e.g. deploy/dds/discovery-server.xml: id 0 on 127.0.0.1:11811) before the "
               "agents, wait until it listens, and stop it after the run; with --print-commands, print its command "
               "first (role discovery-server)");
  app.add_option("--restart", f.restarts,
                 "How many times an agent that crashes is started again with the same command (the world, which is "
                 "the run itself, never is); default " + std::to_string(kDefaultRealTimeRestarts) +
                 " in real time, 0 in lockstep. Restarted agents rejoin over UDP (--profile deploy/dds/udp-only.xml); "
                 "each restart is logged and recorded in OUT/<system>/agents.json")
      ->check(CLI::Range(0, 100));
  app.add_option("--security", f.security,
                 "DDS-Security: the directory deploy/security/make-keys.sh made for the scenario; every agent "
                 "authenticates with its own certificate there and may publish only what its permissions grant "
                 "(docs/security.md). Agents then start a second apart")
      ->check(CLI::ExistingDirectory);
  app.add_flag("--record", f.record,
               "Also record each system's run with argus-record into OUT/<system>/run.mcap (its summary in "
               "record.json): the world waits until the recorder has matched every writer of the run, so the file "
               "holds the run from its first tick, for argus-replay --lockstep to reproduce; what never reached the "
               "recorder is counted in record.json's missed_per_topic (docs/recording.md). "
               "Not with --security or --print-compose");
  argus::add_limits_flag(app, f.limits);
  app.add_option("--discovery-server-exe", f.discovery_server_exe,
                 "The discovery server executable, looked up on the PATH (Debian's fastdds-tools)");
  if (const auto status = argus::parse_cli(app, argc, argv)) return *status;

  auto log = spdlog::stderr_color_mt("argus-launch");
  log->set_level(spdlog::level::from_str(f.log_level));
  std::signal(SIGINT, [](int) { g_stop = true; });
  std::signal(SIGTERM, [](int) { g_stop = true; });
  return argus::guarded_main(
      *log,
      [&] {
        argus::Scenario scenario = argus::load_scenario(f.scenario, f.limits);
        if (!f.policy.empty()) argus::override_policy(scenario, f.policy);
        // Every name and policy must hold before anything starts.
        const std::vector<std::string> systems = argus::checked_systems(scenario, f.systems);
        check_record_flags(f);
        if (!f.print_commands && !f.print_compose) argus::prepare_output_dir(f.out);  // printing writes nothing
        const std::uint64_t seed = f.seed.value_or(scenario.seed);
        if (f.print_compose) {
          print_compose(scenario, f, seed);
          return argus::kExitOk;
        }
        const std::string bin = f.bin_dir.empty() ? default_bin_dir() : f.bin_dir;
        std::optional<ServerCommand> server;
        if (f.discovery_server) server = discovery_server_command(f);
        bool lost_any = false;
        for (const std::string& system : systems) {
          const std::vector<AgentCommand> commands = cluster_of(scenario, f, bin, system, seed);
          if (f.print_commands) {
            if (server) {
              std::printf("discovery-server");
              for (const std::string& a : server->argv) std::printf(" %s", a.c_str());
              std::printf("\n");
            }
            for (const AgentCommand& c : commands) {
              std::printf("%s", c.role.c_str());
              for (const std::string& a : c.argv) std::printf(" %s", a.c_str());
              std::printf("\n");
            }
            continue;
          }
          argus::launch::ProcessGroup group;
          if (server) {
            // Clients that start before their server only retry later (every 450 ms): start it first.
            fs::create_directories(fs::path(f.out) / system);
            const std::string output = (fs::path(f.out) / system / "discovery-server.log").string();
            group.start_service(server->argv[0], server->argv, output);
            group.wait_for_output(server->argv[0], "Server is running", std::chrono::seconds(10));
            log->info("{}: discovery server {} listening on {}:{} (output in {})", system, server->server.guid_prefix,
                      server->server.address, server->server.port, output);
          }
          const int restarts = restarts_per_agent(f);
          if (f.record) fs::create_directories(recording_staging(f, system));
          for (const AgentCommand& c : commands) {
            if (!f.security.empty() && &c != &commands.front()) std::this_thread::sleep_for(kSecuredStartSpacing);
            // A new world would be a new run, a new recorder a file with a gap.
            const bool once = c.role == "world" || c.role == "record";
            group.start(c.name, c.argv, once ? 0 : restarts, c.stdout_file);
          }
          log->info("{}: {} agent processes on domain {}{}", system, group.children().size(), f.domain,
                    restarts > 0 ? fmt::format(", each but the world restarted up to {} times", restarts) : "");
          // In real time a sensor agent may die without stopping the run: the judge leaves it out.
          const bool realtime = f.clock == "realtime";
          const auto on_restart = [&](const argus::launch::Child& c, const std::string& how) {
            log->warn("{}: {} {}; started again ({} restart(s) left){}", system, c.name, how, c.restarts_left,
                      f.profile.empty() ? " -- over shared memory a restarted agent may hear nothing; use --profile "
                                          "deploy/dds/udp-only.xml (docs/protocol.md, Late joining)" : "");
          };
          const auto outcome = group.wait(
              [] { return g_stop.load(); },
              [&](const std::string& name) { return realtime && name.rfind("argus-sensor", 0) == 0; }, on_restart);
          // Whatever happened, the agents' record, and the world's results as far as it got (a
          // world told to stop writes the instants it has served).
          write_agent_report(fs::path(f.out) / system, group.children(), server);
          keep_recording(f, system, *log);
          if (outcome.interrupted) {
            log->error("{}: stopped by a signal; every agent was terminated (what the world had recorded is in {})", system,
                       (fs::path(f.out) / system).string());
            return argus::kExitInterrupted;
          }
          if (!outcome.ok) {
            log->error("{}: {}; the other agents were terminated (what the world had recorded is in {})", system,
                       outcome.failure, (fs::path(f.out) / system).string());
            return argus::kExitFailure;
          }
          for (const std::string& lost : outcome.lost) {
            log->error("{}: {}; the run went on without it", system, lost);
            lost_any = true;
          }
        }
        if (!f.print_commands) print_table(f.out, systems);
        return lost_any ? argus::kExitAgentLost : argus::kExitOk;
      },
      [] { return g_stop.load(); });
}
