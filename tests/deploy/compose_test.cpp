// Docker's engine does not run here, so the compose file and Dockerfile are checked by
// reading them: one service per agent, each running the agent executable the launcher runs
// with the flags the agents accept, on files that exist in the repository.

#include "argus/scenario/scenario.hpp"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

namespace {

const std::filesystem::path kSource = ARGUS_SOURCE_DIR;

std::string flag_value(const YAML::Node& args, const std::string& flag) {
  for (size_t i = 0; i + 1 < args.size(); ++i)
    if (args[i].as<std::string>() == flag) return args[i + 1].as<std::string>();
  return "";
}

TEST(Compose, OneServicePerAgentWithTheLaunchersFlags) {
  const YAML::Node compose = YAML::LoadFile((kSource / "deploy/docker-compose.yml").string());
  const YAML::Node services = compose["services"];
  ASSERT_TRUE(services.IsMap());
  // The agents argus-launch starts for a heuristic system: world, tracker, coordinator, one
  // sensor agent per sensor of the scenario, and the data-fusion agent.
  std::map<std::string, std::string> agents{{"world", "argus-world"}, {"tracker", "argus-tracker"},
                                            {"coordinator", "argus-coordinator"}, {"fusion", "argus-fusion"}};
  const std::string named = flag_value(services["world"]["command"], "--scenario");
  const argus::Scenario scenario = argus::load_scenario((kSource / named).string());
  for (const argus::SensorSpec& spec : scenario.sensors) {
    const std::string service = "sensor-" + spec.sensor.id;
    agents[service] = "argus-sensor";
    ASSERT_TRUE(services[service].IsMap()) << "no service for sensor " << spec.sensor.id;
    EXPECT_EQ(flag_value(services[service]["entrypoint"], "--id"), spec.sensor.id) << service;
  }
  EXPECT_EQ(services.size(), agents.size()) << "one service per agent, no more";
  std::set<std::string> runs;
  for (const auto& [service, executable] : agents) {
    const YAML::Node s = services[service];
    ASSERT_TRUE(s.IsMap()) << service;
    EXPECT_EQ(s["entrypoint"][0].as<std::string>(), executable) << service;
    EXPECT_EQ(s["network_mode"].as<std::string>(), "host") << service << ": DDS discovery needs the host network";
    const YAML::Node args = s["command"];
    const std::string scenario = flag_value(args, "--scenario"), profile = flag_value(args, "--profile");
    EXPECT_TRUE(std::filesystem::exists(kSource / scenario)) << service << " names a missing scenario " << scenario;
    EXPECT_TRUE(std::filesystem::exists(kSource / profile)) << service << " names a missing profile " << profile;
    runs.insert(scenario + "|" + flag_value(args, "--system") + "|" + flag_value(args, "--seed") + "|" +
                flag_value(args, "--domain"));
  }
  EXPECT_EQ(runs.size(), 1u) << "all agents must join the same run (scenario, system, seed, domain)";
  EXPECT_EQ(flag_value(services["world"]["entrypoint"], "--out"), "runs/compose");
}

TEST(Compose, DockerfileBuildsWithTheProjectsOwnScripts) {
  std::ifstream in(kSource / "deploy/Dockerfile");
  std::stringstream text;
  text << in.rdbuf();
  const std::string dockerfile = text.str();
  EXPECT_NE(dockerfile.find("FROM debian:12"), std::string::npos);
  EXPECT_NE(dockerfile.find("./tools/install-deps.sh"), std::string::npos);
  EXPECT_NE(dockerfile.find("./tools/build.sh"), std::string::npos);
  EXPECT_NE(dockerfile.find("build/agents"), std::string::npos) << "the agents must be on the PATH";
}

}  // namespace
