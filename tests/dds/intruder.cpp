// argus-test-intruder: a hostile participant built from the project's own IDL, for
// tests/integration/intruder_test.sh. It joins a run's partition and keeps publishing what no
// genuine agent would, until it is stopped:
//   decision-unknown-sensor  decisions whose tasks name a sensor the cell does not have (S99)
//   decision-future-round    well-formed decisions for round 0xFFFFFFFF
//   decision-over-k          decisions fusing every sensor, for rounds 1 to 200 over and over
//   verdict-satisfied        verdicts "satisfied" for every round from 1 to 200, all at once, over
//                            and over
//   proposal-flood           first-ranked proposals of S99 for ever newer far-future rounds, as fast
//                            as it can write them
// It names its participant argus-intruder, so a log that names senders names it.

#include "argus/dds/contract.hpp"
#include "argus/dds/node.hpp"

#include "argusPubSubTypes.h"

#include <CLI/CLI.hpp>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <string>
#include <thread>
#include <vector>

namespace {

using namespace argus;
using namespace argus::dds;
using eprosima::fastdds::dds::DataWriter;

volatile std::sig_atomic_t g_stop = 0;

msg::DemandPrediction some_prediction() {
  msg::DemandPrediction p;
  p.demand(0);
  p.time(1.0);
  p.mean().x(0.5);
  p.mean().y(0.5);
  p.covariance({1e-4, 0, 0, 0, 1e-4, 0, 0, 0, 1e-4});
  return p;
}

// A decision in the form the world reads: one task per listed sensor, the first `fused` of
// them assigned to the first instant.
msg::Decision decision(std::uint32_t round, const std::vector<std::string>& sensors, size_t fused) {
  msg::Decision d;
  d.round(round);
  d.coordination(msg::COORDINATION_RESOLVED);
  d.planned({some_prediction()});
  std::vector<msg::Task> tasks;
  std::vector<std::string> subset;
  for (size_t i = 0; i < sensors.size(); ++i) {
    msg::Task t;
    t.sensor(sensors[i]);
    t.role(i < fused ? msg::TASK_ASSIGNED : msg::TASK_IDLE);
    t.slot(i < fused ? 0 : -1);
    t.goal().u(0.0);  // drive every sensor to the rail's end
    tasks.push_back(t);
    if (i < fused) subset.push_back(sensors[i]);
  }
  d.tasks(tasks);
  d.fusion_subset(subset);
  return d;
}

void attack(const std::string& kind, Node& node, const std::vector<std::string>& sensors, double rate) {
  DataWriter* decisions = node.writer<msg::DecisionPubSubType>(TopicId::kDecision);
  DataWriter* verdicts = node.writer<msg::VerdictPubSubType>(TopicId::kVerdict);
  DataWriter* proposals = node.writer<msg::ProposalPubSubType>(TopicId::kProposal);
  const auto period = std::chrono::duration<double>(rate > 0 ? 1.0 / rate : 0.0);
  std::vector<std::string> with_unknown = sensors;
  with_unknown.back() = "S99";
  for (std::uint32_t i = 0; !g_stop; ++i) {
    const std::uint32_t round = 1 + i % 200;
    if (kind == "decision-unknown-sensor") {
      msg::Decision d = decision(round, with_unknown, 1);
      decisions->write(&d);
    } else if (kind == "decision-future-round") {
      msg::Decision d = decision(0xFFFFFFFFu, sensors, 1);
      decisions->write(&d);
    } else if (kind == "decision-over-k") {
      msg::Decision d = decision(round, sensors, sensors.size());
      decisions->write(&d);
    } else if (kind == "verdict-satisfied") {
      // Every round at once, again and again: one is there before the referee's, whichever
      // round the run is in.
      for (std::uint32_t r = 1; r <= 200; ++r) {
        msg::Verdict v;
        v.round(r);
        v.satisfied(true);
        verdicts->write(&v);
      }
    } else if (kind == "proposal-flood") {
      msg::Proposal p;
      p.sensor("S99");
      p.round(1000000u + i);
      p.rank(1);
      p.exhausted(true);
      proposals->write(&p);
    }
    if (rate > 0) std::this_thread::sleep_for(period);
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"argus-test-intruder: a hostile participant on a run's partition (tests only)"};
  std::string kind, partition, profile, security;
  int domain = 0;
  double rate = 50.0;
  std::vector<std::string> sensors;
  app.add_option("attack", kind, "What to publish")
      ->required()
      ->check(CLI::IsMember({"decision-unknown-sensor", "decision-future-round", "decision-over-k", "verdict-satisfied",
                             "proposal-flood"}));
  app.add_option("--domain", domain, "DDS domain id")->required();
  app.add_option("--partition", partition, "The run's partition, argus/<scenario>/<system>/<seed>")->required();
  app.add_option("--sensors", sensors, "The cell's sensor ids")->required()->delimiter(',');
  app.add_option("--rate", rate, "Samples per second; 0: as fast as it can (proposal-flood ignores it)");
  app.add_option("--profile", profile, "Fast DDS XML profile");
  app.add_option("--security", security, "A deploy/security directory whose identity 'argus-intruder' it uses");
  CLI11_PARSE(app, argc, argv);
  std::signal(SIGINT, [](int) { g_stop = 1; });
  std::signal(SIGTERM, [](int) { g_stop = 1; });
  try {
    Node node(domain, "argus-intruder", profile, partition, security);
    std::fprintf(stderr, "argus-test-intruder: %s on domain %d, partition %s\n", kind.c_str(), domain, partition.c_str());
    attack(kind, node, sensors, kind == "proposal-flood" ? 0.0 : rate);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "argus-test-intruder: %s\n", e.what());
    return 1;
  }
  return 0;
}
