#pragma once
// DDS-Security for a cluster (docs/security.md): every agent authenticates with its own
// certificate (Fast DDS's builtin PKI-DH), may publish and subscribe only what the wire contract
// says its role does (builtin Access-Permissions), and the contract's topics travel encrypted
// (builtin AES-GCM-GMAC).
//
// The permissions are derived from the contract table (contract.hpp), never written by hand:
// `topic_access` asks the table what a role writes and reads in one kind of system, and
// `permissions_xml` grants exactly that in the partitions of the scenario's systems of that
// kind. `governance_xml` protects every topic of the table. deploy/security/make-keys.sh
// signs both with the scenario's CA (argus-contract prints them), and a Node given the
// directory it wrote loads its agent's identity from it (`identity_files`).
//
// DDS permissions see topics and partitions, not samples: "only sensor S1 proposes for S1" is
// beyond them. `AuthenticatedSenders` tells a reader which agent's participant wrote a sample
// and says how far that can be trusted in Fast DDS 2.9.

#include "argus/dds/contract.hpp"
#include "argus/scenario/scenario.hpp"

#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/rtps/common/Guid.h>

#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace argus::dds {

// One agent of a cluster: its role and, for a sensor agent, the id of its sensor.
struct Agent {
  AgentRole role = AgentRole::kWorld;
  std::string sensor_id;  // sensor agents only
};

// The participant's name, which is also its certificate's common name and its directory under
// the security directory: "argus-world", "argus-sensor-S1", ...
std::string participant_name(const Agent& agent);
// The agent a participant name names; throws ArgusError for a name no agent has.
Agent agent_named(const std::string& name);

// Every agent that some system of the scenario runs, in AgentRole order (a sensor agent per
// sensor, in the scenario's order): a role is run when the wire contract gives it a topic in the
// kind of some system of the scenario (no coordinator when every system is dispatched by agents).
std::vector<Agent> agents_of(const Scenario& scenario);

// The certificate subject of an agent as the permissions grant names it (RFC 4514 order, most
// specific first), and as `openssl req -subj` takes it.
std::string subject_name(const Agent& agent);         // "CN=argus-judge,O=Argus"
std::string openssl_subject(const Agent& agent);      // "/O=Argus/CN=argus-judge"

// The topics a role publishes and subscribes to in one kind of system, in contract order.
struct TopicAccess {
  std::vector<std::string> publish;
  std::vector<std::string> subscribe;
};
TopicAccess topic_access(AgentRole role, DispatcherKind kind);

// The partition expression that matches every run of one system of the scenario, whatever its
// seed: "argus/<scenario>/<system>/*" (run_partition's form). Throws ArgusError when a name holds
// a character that fnmatch would read as a pattern (* ? [ ] \).
std::string system_partitions(const Scenario& scenario, const SystemSpec& system);

// The DDS domain ids a document covers, both ends included.
struct DomainRange {
  int min = 0;
  int max = 232;
};

// The dates a permissions grant is valid between, as xs:dateTime in UTC ("2025-01-31T00:00:00").
struct Validity {
  std::string not_before;
  std::string not_after;
};

// The governance document: in `domains`, only authenticated participants that the
// permissions let join take part; discovery and liveliness are encrypted; every topic of the
// wire contract is read- and write-access controlled, its submessages signed and its payloads
// encrypted. A topic outside the contract cannot be created at all.
std::string governance_xml(const DomainRange& domains = {});

// The permissions document of one agent: one grant for its subject that allows it to publish
// and subscribe to each topic the contract gives its role, in the partitions of exactly the
// scenario's systems whose kind gives it that topic (so a coordinator cannot publish a decision
// in a system the judge decides); everything else is denied. One allow rule per set of systems,
// because Fast DDS 2.9 judges a topic by the first rule that names it. Throws ArgusError for an agent the scenario does not run (a sensor id it lacks, a
// judge with no agents system).
std::string permissions_xml(const Scenario& scenario, const Agent& agent, const Validity& validity,
                            const DomainRange& domains = {});

// The files a secured participant of `agent_name` reads from a directory that
// deploy/security/make-keys.sh wrote: DIR/ca/{identity_ca,permissions_ca}.pem,
// DIR/governance.p7s and DIR/<agent_name>/{cert.pem,key.pem,permissions.p7s}. Paths are
// absolute. Throws ArgusError naming the agent and the first file that is missing.
struct IdentityFiles {
  std::string identity_ca;
  std::string permissions_ca;
  std::string governance;
  std::string certificate;
  std::string private_key;
  std::string permissions;
};
IdentityFiles identity_files(const std::string& dir, const std::string& agent_name);

// The participant QoS properties that switch on the three builtin plugins with these files
// (values as file:// URIs), in the order Fast DDS documents them.
std::vector<std::pair<std::string, std::string>> security_properties(const IdentityFiles& files);

// Which agent's participant wrote a sample, for the participants Fast DDS has authorized.
//
// Feed it a participant listener's discovery and authentication callbacks (a Node does);
// `agent_of` then names the agent, by the common name in the identity token that the writer's
// participant announced when it was first discovered, but only once Fast DDS has reported that
// participant AUTHORIZED (it passed PKI-DH authentication with a certificate of our CA, and its
// CA-signed permissions were validated). The writer's GUID prefix is its participant's.
//
// How far to trust it (docs/security.md, "Who wrote a sample"): a stock Fast DDS fills the
// identity token from its own certificate and no application can change it (unlike the
// participant name, which any application sets), but Fast DDS 2.9's PKI-DH does not compare the
// token's subject with the certificate it authenticates (validate_remote_identity leaves the
// token's dds.cert.sn unused). A holder of a stolen agent key running a modified Fast DDS can
// therefore claim another agent's name here; it still cannot exceed its own role's permissions.
class AuthenticatedSenders {
 public:
  void on_discovery(const eprosima::fastrtps::rtps::ParticipantDiscoveryInfo& info);
  void on_authentication(const eprosima::fastrtps::rtps::ParticipantAuthenticationInfo& info);

  // The agent ("argus-sensor-S1") of the authorized participant that `writer` belongs to, or
  // nothing for a participant that is unknown, not (or no longer) authorized, or whose token names
  // no common name.
  std::optional<std::string> agent_of(const eprosima::fastrtps::rtps::GUID_t& writer) const;
  std::optional<std::string> agent_of(const eprosima::fastdds::dds::SampleInfo& info) const;

  // The number of participants authorized now (a test's or a start-up wait's condition).
  size_t authorized() const;

 private:
  mutable std::mutex mutex_;
  std::map<eprosima::fastrtps::rtps::GuidPrefix_t, std::string> announced_;  // prefix -> token's dds.cert.sn
  std::set<eprosima::fastrtps::rtps::GuidPrefix_t> authorized_;
};

// The common name of an OpenSSL one-line subject ("/O=Argus/CN=argus-judge" -> "argus-judge"),
// or nothing when it has none.
std::optional<std::string> common_name(const std::string& oneline_subject);

}  // namespace argus::dds
