// argus-fusion as a process, fed by hand over DDS: this test plays the world (readings, the
// end of the run on the status topic) and the sensor agents (measurements, good and bad). Bad measurements (NaN, a
// sensor that did not read, an unknown sensor id, a stale demand instant) are turned away with
// a logged reason; the agent keeps fusing and exits cleanly at the end of the run.

#include "agent_process.hpp"
#include "test_domain.hpp"
#include "argus/dds/convert.hpp"
#include "argus/dds/cluster.hpp"
#include "argus/dds/node.hpp"
#include "argus/scenario/scenario.hpp"

#include <gtest/gtest.h>

namespace argus::dds {
namespace {

using eprosima::fastdds::dds::DataReader;
using eprosima::fastdds::dds::DataWriter;

const char* kScenario = ARGUS_SOURCE_DIR "/deploy/scenarios/naish2001-straight.yaml";

Measurement good(size_t sensor, int demand) {
  Measurement m;
  m.sensor = sensor;
  m.demand = demand;
  m.time = 0.6 * demand;  // its instant's, as readings() has it
  m.position = Vec3(0.5, 0.5, 0.0);
  m.covariance = Covariance::Identity(2, 2) * 1e-4;
  return m;
}

ReadingsMessage readings(int demand, std::initializer_list<size_t> sensors) {
  ReadingsMessage r;
  r.demand = demand;
  r.time = 0.6 * demand;
  for (size_t s : sensors) r.readings.push_back({s, demand, r.time, {0.5, 0.0, 1.0}, Vec3(0.3, 0.0, 0.0), std::nullopt});
  return r;
}

TEST(FusionProcess, TurnsAwayBadMeasurementsAndKeepsFusing) {
  const int kDomain = test::claim_domain_for_this_test();
  const Scenario s = load_scenario(kScenario);
  AgentConfig config;
  config.system = "slow";
  const std::string run = run_id(s, config);
  const std::vector<std::string> ids = sensor_ids(s);

  Inbox<msg::FusedEstimate> fused;
  Inbox<msg::AgentStatus> statuses;
  Node node(kDomain, "fusion-test", "", run_partition(run));
  DataWriter* world_status = node.writer<msg::AgentStatusPubSubType>(TopicId::kWorldStatus);
  DataWriter* world_readings = node.writer<msg::ReadingSetPubSubType>(TopicId::kReadings);
  std::vector<DataWriter*> sensors;  // one writer per sensor agent, as the agent expects
  for (size_t i = 0; i < ids.size(); ++i) sensors.push_back(node.writer<msg::MeasurementPubSubType>(TopicId::kMeasurement));
  node.reader<msg::FusedEstimatePubSubType>(TopicId::kFused, &fused);
  node.reader<msg::AgentStatusPubSubType>(TopicId::kAgentStatus, &statuses);

  AgentProcess agent(ARGUS_AGENT_EXE, kScenario, "slow", kDomain, ::testing::TempDir() + "argus-fusion-test.log");
  ASSERT_TRUE(agent.started());
  const auto never = [] { return false; };
  const auto ready = statuses.take([&](const msg::AgentStatus& m) { return m.agent() == "fusion" && m.state() == msg::AGENT_READY; },
                                   Clock::now() + std::chrono::seconds(20), never);
  ASSERT_TRUE(ready.has_value()) << agent.log();

  publish(world_readings, to_wire(readings(0, {0, 1, 2}), ids));
  // DDS does not order samples across writers: the agent holds a measurement that comes before
  // its instant's readings until they arrive.
  Measurement nan = good(1, 0);
  nan.position.x() = std::nan("");
  // One writer keeps its samples in order: S3's measurement, which completes the instant, comes
  // after every bad one.
  publish(sensors[0], to_wire(good(0, 0), ids));
  publish(sensors[0], to_wire(nan, ids));
  publish(sensors[0], to_wire(good(3, 0), ids));  // S4 did not read at demand 0
  msg::Measurement unknown = to_wire(good(0, 0), ids);
  unknown.sensor("S9");
  publish(sensors[0], unknown);
  publish(sensors[0], to_wire(good(2, 0), ids));
  const auto first = fused.take([](const msg::FusedEstimate& f) { return f.demand() == 0; },
                                Clock::now() + std::chrono::seconds(20), never);
  ASSERT_TRUE(first.has_value()) << agent.log();
  const FusedMessage f0 = from_wire(*first, ids);
  ASSERT_EQ(f0.estimates.size(), 2u);
  EXPECT_NEAR(f0.estimates[0].position.x(), 0.5, 1e-9);
  ASSERT_EQ(f0.rejected.size(), 1u);
  EXPECT_EQ(f0.rejected[0].first, 1u);
  EXPECT_NE(f0.rejected[0].second.find("not a finite number"), std::string::npos);

  // Stale: demand 0 is fused. A new measurement (an exact copy would be a writer's resend of
  // its history after a lost peer came back: Inbox drops those without a word).
  Measurement late = good(2, 0);
  late.position.x() = 0.51;
  publish(sensors[0], to_wire(late, ids));
  publish(sensors[0], to_wire(good(0, 1), ids));  // maybe before its readings: it is held
  publish(world_readings, to_wire(readings(1, {0}), ids));
  const auto second = fused.take([](const msg::FusedEstimate& f) { return f.demand() == 1; },
                                 Clock::now() + std::chrono::seconds(20), never);
  ASSERT_TRUE(second.has_value()) << agent.log();
  EXPECT_EQ(from_wire(*second, ids).estimates.size(), 2u);

  publish(world_status, status_of("world", msg::AGENT_ENDING));  // the world's word that the run is over
  EXPECT_EQ(agent.wait_exit(std::chrono::seconds(20)), 0) << agent.log();
  const std::string log = agent.log();
  EXPECT_NE(log.find("did not read at demand instant 0"), std::string::npos) << log;
  EXPECT_NE(log.find("unknown sensor 'S9'"), std::string::npos) << log;
  EXPECT_NE(log.find("stale demand instant 0"), std::string::npos) << log;
}

// A world built from another version of the protocol: the agent refuses to go on with it and
// says which versions met.
TEST(FusionProcess, RefusesAWorldOfAnotherProtocolVersion) {
  const int kDomain = test::claim_domain_for_this_test();
  const Scenario s = load_scenario(kScenario);
  AgentConfig config;
  config.system = "slow";
  const std::string run = run_id(s, config);
  const std::vector<std::string> ids = sensor_ids(s);
  Inbox<msg::AgentStatus> statuses;
  Node node(kDomain, "fusion-test", "", run_partition(run));
  DataWriter* world_status = node.writer<msg::AgentStatusPubSubType>(TopicId::kWorldStatus);
  node.writer<msg::ReadingSetPubSubType>(TopicId::kReadings);
  for (size_t i = 0; i < ids.size(); ++i) node.writer<msg::MeasurementPubSubType>(TopicId::kMeasurement);
  Inbox<msg::FusedEstimate> fused;
  node.reader<msg::FusedEstimatePubSubType>(TopicId::kFused, &fused);
  node.reader<msg::AgentStatusPubSubType>(TopicId::kAgentStatus, &statuses);

  AgentProcess agent(ARGUS_AGENT_EXE, kScenario, "slow", kDomain, ::testing::TempDir() + "argus-fusion-version.log");
  ASSERT_TRUE(agent.started());
  const auto ready = statuses.take([](const msg::AgentStatus& m) { return m.state() == msg::AGENT_READY; },
                                   Clock::now() + std::chrono::seconds(20), [] { return false; });
  ASSERT_TRUE(ready.has_value()) << agent.log();
  EXPECT_EQ(ready->protocol(), protocol_version());
  msg::AgentStatus old_world = status_of("world", msg::AGENT_STARTING);
  old_world.protocol(protocol_version() - 1);
  publish(world_status, old_world);
  EXPECT_EQ(agent.wait_exit(std::chrono::seconds(20)), 1) << agent.log();
  const std::string expected = "the world agent speaks protocol version " + std::to_string(protocol_version() - 1) +
                               ", this agent version " + std::to_string(protocol_version());
  EXPECT_NE(agent.log().find(expected), std::string::npos) << agent.log();
}

}  // namespace
}  // namespace argus::dds
