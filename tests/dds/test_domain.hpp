#pragma once
// A DDS domain of the calling test's own, claimed as tests/integration/lib.sh's claim_domain
// claims one for the scripts, from the same locks, so that C++ tests, script tests and other
// ctest runs on the same machine never share a domain: an exclusive flock on
// $ARGUS_TEST_DOMAIN_DIR/D.lock (default /tmp/argus-test-domains) for a D in
// ARGUS_TEST_DOMAIN_FIRST..232 (default 100..232; Fast DDS's port formula limits ids to 0-232),
// searched from a hash of NAME so that a test alone on the machine always gets the same one. The
// lock is held (its descriptor open, and inherited by the agents the test starts) until the
// process exits. Each call claims another domain.

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/file.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>

namespace argus::test {

inline int claim_domain(const std::string& name) {
  constexpr int kLast = 232;
  const char* dir_env = std::getenv("ARGUS_TEST_DOMAIN_DIR");
  const char* first_env = std::getenv("ARGUS_TEST_DOMAIN_FIRST");
  const std::string dir = dir_env ? dir_env : "/tmp/argus-test-domains";
  const int first = first_env ? std::atoi(first_env) : 100;
  if (first < 0 || first > kLast) throw std::runtime_error("ARGUS_TEST_DOMAIN_FIRST: not in 0-232");
  std::filesystem::create_directories(dir);
  std::uint32_t hash = 2166136261u;  // FNV-1a: any stable spread of names will do
  for (const unsigned char c : name) hash = (hash ^ c) * 16777619u;
  const int span = kLast - first + 1;
  for (int i = 0; i < span; ++i) {
    const int domain =
        first + static_cast<int>((hash + static_cast<std::uint32_t>(i)) % static_cast<std::uint32_t>(span));
    const std::string path = dir + "/" + std::to_string(domain) + ".lock";
    const int fd = open(path.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0666);
    if (fd < 0) throw std::runtime_error("cannot open " + path);
    if (flock(fd, LOCK_EX | LOCK_NB) == 0) {
      std::fprintf(stderr, "%s: DDS domain %d (lock %s)\n", name.c_str(), domain, path.c_str());
      return domain;  // fd stays open on purpose: it holds the claim until the process exits
    }
    close(fd);
  }
  throw std::runtime_error("no free DDS domain in " + std::to_string(first) + "-232 (every lock in " + dir +
                           " is held)");
}

// A domain for the running gtest test, claimed under its full name (Suite.Test).
inline int claim_domain_for_this_test() {
  const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
  return claim_domain(info ? std::string(info->test_suite_name()) + "." + info->name() : "no-test");
}

}  // namespace argus::test
