#pragma once
// The processes of one system's run over DDS, written once: argus-launch starts them (and
// `--print-commands` prints them), the world waits for each of them by the name it announces
// (argus::dds::peers_of), and `argus-launch --print-compose` writes them as docker-compose
// services (deploy/compose/). DDS-independent: it only names processes and their flags.

#include "argus/scenario/scenario.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace argus {

// One agent process of a run.
struct ClusterAgent {
  std::string role;  // world, tracker, coordinator, sensor, referee, judge or fusion
  std::string executable;  // its file name in agents/: argus-world, argus-sensor, ...
  std::string sensor_id;  // the sensor a sensor agent drives; empty for every other role
  // What this agent takes after the flags every agent of the run shares (shared_flags): the
  // world's `--out DIR`, a sensor agent's `--id ID`; nothing for the others.
  std::vector<std::string> role_flags;

  // The name it announces on the status topic, which the world waits for: "sensor:S1", "judge".
  std::string status_name() const;
  // Its name in logs and OUT/<system>/agents.json: "argus-sensor --id S1", "argus-judge".
  std::string label() const;
  // Its docker-compose service: "sensor-S1", "judge".
  std::string service() const;
};

// The agents of `system`'s run, in the order argus-launch starts them: the world (writing its
// result files under out_dir), the tracker, the coordinator unless agents dispatch the system,
// one sensor agent per sensor in the scenario's order, the referee and the judge when agents
// dispatch it, and the data-fusion agent.
std::vector<ClusterAgent> cluster_topology(const Scenario& scenario, const SystemSpec& system,
                                           const std::string& out_dir);

// The flags every agent of one run takes alike, as argus-launch passes them. Every agent of a
// run must be given the same values: the scenario, system and seed name the run's partition.
struct RunFlags {
  std::string scenario;  // the scenario file, as the agents will see its path
  std::string system;
  std::uint64_t seed = 1;
  int domain = 0;
  std::string log_level = "info";
  double timeout_s = 60.0;
  std::string clock = "lockstep";
  std::string profile;  // Fast DDS XML profile file; empty: Fast DDS's defaults
  std::string policy;  // learned policy overriding the scenario's; empty: none
  std::string security;  // deploy/security/make-keys.sh's directory; empty: no DDS-Security
  double limits_scale = 1.0;  // --limits-scale (docs/scenarios.md, "Limits"); passed on when not 1
};

// `run` as command-line flags, in argus-launch's order (optional ones only when set).
std::vector<std::string> shared_flags(const RunFlags& run);

// A whole command line: `executable_path`, the shared flags, then the agent's own.
std::vector<std::string> agent_command(const ClusterAgent& agent, const RunFlags& run,
                                       const std::string& executable_path);

// How a run becomes a docker-compose file (deploy/Dockerfile's image).
struct ComposeOptions {
  // The repository root as seen from the directory the compose file is written to: compose
  // resolves the build context and the volumes from there ("..": deploy/, "../..": deploy/compose/).
  std::string root = "..";
  std::string image = "argus:latest";
  std::string workdir = "/argus";  // the image's WORKDIR, where relative paths in the flags resolve
  int restarts = 0;  // "restart: on-failure:N" for every agent but the world when > 0
};

// The run of `run.system` as a docker-compose file: one service per agent of its topology, in
// start order, each sharing the host network and IPC (Fast DDS discovery and shared memory work
// as on loopback), the entrypoint its executable and the command exactly the flags argus-launch
// passes it; the world's --out and, with DDS-Security, the keys directory mounted from the host.
// Byte-identical for the same arguments, so a shipped file can be compared with it.
std::string compose_file(const Scenario& scenario, const RunFlags& run, const std::string& out_dir,
                         const ComposeOptions& options);

}  // namespace argus
