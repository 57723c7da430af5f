// argus-bench-pingpong: the bare Fast DDS round trip between two processes, the baseline the
// decision-round figures are divided by. The ping carries a Tick of four sensor states (the
// size of a real tick); the pong process (this executable with --pong) echoes it back.

#include "argus/app/cli.hpp"
#include "argus/dds/node.hpp"

#include "argusPubSubTypes.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <thread>
#include <vector>

extern char** environ;

namespace {

namespace msg = argus::msg;
using Clock = std::chrono::steady_clock;

msg::Tick ping(std::uint32_t seq) {
  msg::Tick t;
  t.round(seq);
  t.states(std::vector<msg::RailState>(4));
  return t;
}

int pong(int domain, const std::string& profile) {
  argus::dds::Inbox<msg::Tick> inbox;
  argus::dds::Node node(domain, "argus-pong", profile, "argus-bench");
  auto* writer = node.writer(node.topic<msg::TickPubSubType>("argus/bench/pong"), argus::dds::Durability::kVolatile);
  node.reader(node.topic<msg::TickPubSubType>("argus/bench/ping"), argus::dds::Durability::kVolatile, &inbox);
  for (;;) {
    auto sample = inbox.take([](const msg::Tick&) { return true; }, Clock::now() + std::chrono::seconds(30), [] { return false; });
    if (!sample || sample->action() == msg::ROUND_FINISH) return sample ? 0 : 1;
    argus::dds::publish(writer, *sample);
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"argus-bench-pingpong: median and p99 round trip of a tick-sized sample between two DDS processes."};
  argus::standard_cli(app);
  int domain = 90, samples = 2000;
  bool is_pong = false;
  std::string profile;
  argus::add_domain_flag(app, domain, "the ping and the pong use the same");
  app.add_option("--samples", samples, "Round trips to time")->check(CLI::PositiveNumber);
  argus::add_profile_flag(app, profile);
  app.add_flag("--pong", is_pong, "Run as the echoing side");
  if (const auto status = argus::parse_cli(app, argc, argv)) return *status;
  if (is_pong) return pong(domain, profile);

  std::vector<std::string> args{std::filesystem::canonical("/proc/self/exe").string(), "--pong", "--domain", std::to_string(domain)};
  if (!profile.empty()) args.insert(args.end(), {"--profile", profile});
  std::vector<char*> cargs;
  for (auto& a : args) cargs.push_back(a.data());
  cargs.push_back(nullptr);
  pid_t child = -1;
  if (posix_spawn(&child, cargs[0], nullptr, nullptr, cargs.data(), environ) != 0) return 1;

  std::vector<double> us;
  {
    argus::dds::Inbox<msg::Tick> inbox;
    argus::dds::Node node(domain, "argus-ping", profile, "argus-bench");
    auto* writer = node.writer(node.topic<msg::TickPubSubType>("argus/bench/ping"), argus::dds::Durability::kVolatile);
    auto* reader = node.reader(node.topic<msg::TickPubSubType>("argus/bench/pong"), argus::dds::Durability::kVolatile, &inbox);
    const auto deadline = Clock::now() + std::chrono::seconds(30);
    while ((argus::dds::matched(writer) < 1 || argus::dds::matched(reader) < 1) && Clock::now() < deadline)
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    for (int i = 0; i < samples + 100; ++i) {  // the first 100 warm up
      const auto sent = Clock::now();
      argus::dds::publish(writer, ping(static_cast<std::uint32_t>(i)));
      const auto echo = inbox.take([&](const msg::Tick& t) { return t.round() == static_cast<std::uint32_t>(i); },
                                   Clock::now() + std::chrono::seconds(5), [] { return false; });
      if (!echo) break;
      if (i >= 100) us.push_back(std::chrono::duration<double, std::micro>(Clock::now() - sent).count());
    }
    msg::Tick finish = ping(0);
    finish.action(msg::ROUND_FINISH);
    argus::dds::publish(writer, finish);
    writer->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(2, 0));
  }
  int status = 0;
  waitpid(child, &status, 0);
  if (us.size() < static_cast<size_t>(samples)) {
    std::fprintf(stderr, "argus-bench-pingpong: only %zu of %d round trips completed\n", us.size(), samples);
    return 1;
  }
  std::sort(us.begin(), us.end());
  std::printf("{\"samples\": %zu, \"median_us\": %.1f, \"p99_us\": %.1f}\n", us.size(), us[us.size() / 2],
              us[static_cast<size_t>(0.99 * static_cast<double>(us.size()))]);
  return 0;
}
