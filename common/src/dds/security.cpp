// DDS-Security for a cluster (argus/dds/security.hpp): identities, the documents derived from
// the wire contract, and who wrote a sample.

#include "argus/dds/security.hpp"

#include <fastdds/rtps/participant/ParticipantDiscoveryInfo.h>

#include <filesystem>
#include <sstream>

namespace argus::dds {

namespace {

namespace fs = std::filesystem;
using eprosima::fastrtps::rtps::GUID_t;
using eprosima::fastrtps::rtps::ParticipantAuthenticationInfo;
using eprosima::fastrtps::rtps::ParticipantDiscoveryInfo;

constexpr const char* kPrefix = "argus-";
constexpr const char* kSensorPrefix = "argus-sensor-";
constexpr const char* kOrganisation = "Argus";

const std::vector<AgentRole> kRoles = {AgentRole::kWorld,  AgentRole::kTracker, AgentRole::kCoordinator,
                                       AgentRole::kSensor, AgentRole::kReferee, AgentRole::kJudge,
                                       AgentRole::kFusion};

// Characters XML must not see raw in text content.
std::string xml_escaped(const std::string& text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  }
  return out;
}

// Text inside an XML comment, which may not hold "--".
std::string comment_text(const std::string& text) {
  std::string out = xml_escaped(text);
  for (size_t at = out.find("--"); at != std::string::npos; at = out.find("--", at)) out.replace(at, 2, "- -");
  return out;
}

std::string domains_xml(const DomainRange& d, const std::string& indent) {
  if (d.min < 0 || d.max > 232 || d.min > d.max)
    throw ArgusError("security: domain range " + std::to_string(d.min) + ".." + std::to_string(d.max) +
                     " is not within 0..232");
  std::ostringstream out;
  out << indent << "<domains><id_range><min>" << d.min << "</min><max>" << d.max << "</max></id_range></domains>\n";
  return out.str();
}

bool takes_part(AgentRole role, DispatcherKind kind) {
  const TopicAccess access = topic_access(role, kind);
  return !access.publish.empty() || !access.subscribe.empty();
}

bool runs_sensor(const Scenario& scenario, const std::string& id) {
  for (const SensorSpec& s : scenario.sensors)
    if (s.sensor.id == id) return true;
  return false;
}

// One <publish> or <subscribe> section: the topics in the partitions.
std::string action_xml(const char* tag, const std::vector<std::string>& topics,
                       const std::vector<std::string>& partitions) {
  if (topics.empty()) return "";
  std::ostringstream out;
  out << "        <" << tag << ">\n          <topics>\n";
  for (const std::string& t : topics) out << "            <topic>" << xml_escaped(t) << "</topic>\n";
  out << "          </topics>\n          <partitions>\n";
  for (const std::string& p : partitions) out << "            <partition>" << xml_escaped(p) << "</partition>\n";
  out << "          </partitions>\n        </" << tag << ">\n";
  return out.str();
}

// Fast DDS 2.9 takes the first allow rule whose topics name the topic, and checks the endpoint's
// partitions against every partition of that rule (Permissions.cpp, check_create_datawriter).
// So each topic must appear in one rule only, with every partition it is allowed in, and a rule
// must hold only topics allowed in exactly its partitions: one rule per set of systems.
struct RuleGroup {
  std::vector<std::string> partitions;
  std::vector<std::string> systems;
  std::vector<std::string> publish;
  std::vector<std::string> subscribe;
};

// The systems of the scenario in which `role` publishes (or subscribes to) `topic`.
std::vector<const SystemSpec*> systems_where(const Scenario& scenario, AgentRole role, const TopicContract& c,
                                             bool publish) {
  std::vector<const SystemSpec*> found;
  for (const SystemSpec& system : scenario.systems) {
    const ClusterShape shape{system.dispatcher, 1};
    if (publish ? writes(role, c.topic, shape) : reads(role, c.topic, shape)) found.push_back(&system);
  }
  return found;
}

RuleGroup& group_of(std::vector<RuleGroup>& groups, const Scenario& scenario,
                    const std::vector<const SystemSpec*>& systems) {
  std::vector<std::string> partitions;
  for (const SystemSpec* s : systems) partitions.push_back(system_partitions(scenario, *s));
  for (RuleGroup& g : groups)
    if (g.partitions == partitions) return g;
  RuleGroup g{partitions, {}, {}, {}};
  for (const SystemSpec* s : systems) g.systems.push_back(s->name);
  groups.push_back(g);
  return groups.back();
}

std::vector<RuleGroup> rule_groups(const Scenario& scenario, AgentRole role) {
  std::vector<RuleGroup> groups;
  for (const TopicContract& c : wire_contract()) {
    for (const bool publish : {true, false}) {
      const std::vector<const SystemSpec*> systems = systems_where(scenario, role, c, publish);
      if (systems.empty()) continue;
      RuleGroup& g = group_of(groups, scenario, systems);
      (publish ? g.publish : g.subscribe).push_back(c.name);
    }
  }
  return groups;
}

std::string allow_rule_xml(const RuleGroup& g, const DomainRange& domains) {
  std::string names;
  for (const std::string& n : g.systems) names += (names.empty() ? "" : ", ") + n;
  std::ostringstream out;
  out << "      <!-- systems " << comment_text(names) << " -->\n"
      << "      <allow_rule>\n"
      << domains_xml(domains, "        ") << action_xml("publish", g.publish, g.partitions)
      << action_xml("subscribe", g.subscribe, g.partitions) << "      </allow_rule>\n";
  return out.str();
}

std::string topic_rule_xml(const TopicContract& c) {
  // Discovery and liveliness of each endpoint go over the secure builtin channels; only
  // participants whose permissions name the topic may read or write it; submessages (data,
  // heartbeats, acknacks, gaps) carry a MAC, so none can be forged; payloads are encrypted.
  std::ostringstream out;
  out << "        <topic_rule>\n"
      << "          <topic_expression>" << xml_escaped(c.name) << "</topic_expression>\n"
      << "          <enable_discovery_protection>true</enable_discovery_protection>\n"
      << "          <enable_liveliness_protection>true</enable_liveliness_protection>\n"
      << "          <enable_read_access_control>true</enable_read_access_control>\n"
      << "          <enable_write_access_control>true</enable_write_access_control>\n"
      << "          <metadata_protection_kind>SIGN</metadata_protection_kind>\n"
      << "          <data_protection_kind>ENCRYPT</data_protection_kind>\n"
      << "        </topic_rule>\n";
  return out.str();
}

std::string missing(const std::string& agent_name, const std::string& what, const fs::path& path) {
  return "security: agent " + agent_name + " has no " + what + " at " + path.string() +
         " (deploy/security/make-keys.sh writes it; docs/security.md)";
}

std::string existing(const fs::path& path, const std::string& agent_name, const std::string& what) {
  std::error_code error;
  if (!fs::is_regular_file(path, error)) throw ArgusError(missing(agent_name, what, path));
  return fs::absolute(path).lexically_normal().string();
}

std::string file_uri(const std::string& absolute_path) { return "file://" + absolute_path; }

}  // namespace

std::string participant_name(const Agent& agent) {
  if (agent.role == AgentRole::kSensor) {
    if (agent.sensor_id.empty()) throw ArgusError("security: a sensor agent needs its sensor's id");
    return kSensorPrefix + agent.sensor_id;
  }
  return kPrefix + to_string(agent.role);
}

Agent agent_named(const std::string& name) {
  const std::string sensor = kSensorPrefix;
  if (name.rfind(sensor, 0) == 0 && name.size() > sensor.size()) return {AgentRole::kSensor, name.substr(sensor.size())};
  for (const AgentRole role : kRoles)
    if (role != AgentRole::kSensor && name == kPrefix + to_string(role)) return {role, ""};
  throw ArgusError("security: no agent is named '" + name + "' (argus-world, argus-sensor-<id>, ...)");
}

std::vector<Agent> agents_of(const Scenario& scenario) {
  std::vector<Agent> agents;
  for (const AgentRole role : kRoles) {
    bool needed = false;
    for (const SystemSpec& system : scenario.systems) needed = needed || takes_part(role, system.dispatcher);
    if (!needed) continue;
    if (role != AgentRole::kSensor) {
      agents.push_back({role, ""});
      continue;
    }
    for (const SensorSpec& s : scenario.sensors) agents.push_back({role, s.sensor.id});
  }
  return agents;
}

std::string subject_name(const Agent& agent) {
  return "CN=" + participant_name(agent) + ",O=" + kOrganisation;
}

std::string openssl_subject(const Agent& agent) {
  return std::string("/O=") + kOrganisation + "/CN=" + participant_name(agent);
}

TopicAccess topic_access(AgentRole role, DispatcherKind kind) {
  // The table counts sensors; one is enough to ask whether a role is among a topic's parties.
  const ClusterShape shape{kind, 1};
  TopicAccess access;
  for (const TopicContract& c : wire_contract()) {
    if (writes(role, c.topic, shape)) access.publish.push_back(c.name);
    if (reads(role, c.topic, shape)) access.subscribe.push_back(c.name);
  }
  return access;
}

std::string system_partitions(const Scenario& scenario, const SystemSpec& system) {
  for (const std::string* name : {&scenario.name, &system.name})
    if (name->find_first_of("*?[]\\") != std::string::npos)
      throw ArgusError("security: the name '" + *name + "' holds a pattern character (* ? [ ] \\), which the "
                       "permissions' partition expressions would read as a pattern");
  return run_partition(scenario.name + "/" + system.name + "/*");
}

std::string governance_xml(const DomainRange& domains) {
  std::ostringstream out;
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<!-- Argus governance, made by argus-contract --governance from the wire contract. -->\n"
      << "<dds xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\" "
         "xsi:noNamespaceSchemaLocation=\"omg_shared_ca_governance.xsd\">\n"
      << "  <domain_access_rules>\n    <domain_rule>\n"
      << domains_xml(domains, "      ")
      // No participant without a certificate of our CA and permissions that let it join.
      << "      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>\n"
      << "      <enable_join_access_control>true</enable_join_access_control>\n"
      << "      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>\n"
      << "      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>\n"
      // Whole-message protection would encrypt each payload a second time; the topic rules
      // already sign every submessage and encrypt every payload.
      << "      <rtps_protection_kind>NONE</rtps_protection_kind>\n"
      << "      <topic_access_rules>\n";
  for (const TopicContract& c : wire_contract()) out << topic_rule_xml(c);
  out << "      </topic_access_rules>\n    </domain_rule>\n  </domain_access_rules>\n</dds>\n";
  return out.str();
}

std::string permissions_xml(const Scenario& scenario, const Agent& agent, const Validity& validity,
                            const DomainRange& domains) {
  const std::string name = participant_name(agent);
  if (agent.role == AgentRole::kSensor && !runs_sensor(scenario, agent.sensor_id))
    throw ArgusError("security: scenario " + scenario.name + " has no sensor " + agent.sensor_id);
  if (validity.not_before.empty() || validity.not_after.empty())
    throw ArgusError("security: the permissions of " + name + " need both validity dates");
  std::ostringstream rules;
  for (const RuleGroup& g : rule_groups(scenario, agent.role)) rules << allow_rule_xml(g, domains);
  if (rules.str().empty())
    throw ArgusError("security: no system of scenario " + scenario.name + " runs " + name);
  std::ostringstream out;
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<!-- Permissions of " << comment_text(name) << " for scenario " << comment_text(scenario.name)
      << ", made by argus-contract --permissions from the wire contract. -->\n"
      << "<dds xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\" "
         "xsi:noNamespaceSchemaLocation=\"omg_shared_ca_permissions.xsd\">\n"
      << "  <permissions>\n"
      << "    <grant name=\"" << xml_escaped(name) << "\">\n"
      << "      <subject_name>" << xml_escaped(subject_name(agent)) << "</subject_name>\n"
      << "      <validity><not_before>" << xml_escaped(validity.not_before) << "</not_before><not_after>"
      << xml_escaped(validity.not_after) << "</not_after></validity>\n"
      << rules.str() << "      <default>DENY</default>\n"
      << "    </grant>\n  </permissions>\n</dds>\n";
  return out.str();
}

IdentityFiles identity_files(const std::string& dir, const std::string& agent_name) {
  const fs::path root(dir);
  std::error_code error;
  if (!fs::is_directory(root, error))
    throw ArgusError("security: agent " + agent_name + ": the security directory " + dir + " does not exist");
  const fs::path own = root / agent_name;
  IdentityFiles files;
  files.identity_ca = existing(root / "ca" / "identity_ca.pem", agent_name, "identity CA certificate");
  files.permissions_ca = existing(root / "ca" / "permissions_ca.pem", agent_name, "permissions CA certificate");
  files.governance = existing(root / "governance.p7s", agent_name, "signed governance document");
  files.certificate = existing(own / "cert.pem", agent_name, "identity certificate");
  files.private_key = existing(own / "key.pem", agent_name, "private key");
  files.permissions = existing(own / "permissions.p7s", agent_name, "signed permissions document");
  return files;
}

std::vector<std::pair<std::string, std::string>> security_properties(const IdentityFiles& files) {
  return {
      {"dds.sec.auth.plugin", "builtin.PKI-DH"},
      {"dds.sec.auth.builtin.PKI-DH.identity_ca", file_uri(files.identity_ca)},
      {"dds.sec.auth.builtin.PKI-DH.identity_certificate", file_uri(files.certificate)},
      {"dds.sec.auth.builtin.PKI-DH.private_key", file_uri(files.private_key)},
      {"dds.sec.access.plugin", "builtin.Access-Permissions"},
      {"dds.sec.access.builtin.Access-Permissions.permissions_ca", file_uri(files.permissions_ca)},
      {"dds.sec.access.builtin.Access-Permissions.governance", file_uri(files.governance)},
      {"dds.sec.access.builtin.Access-Permissions.permissions", file_uri(files.permissions)},
      {"dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC"},
  };
}

std::optional<std::string> common_name(const std::string& oneline_subject) {
  const std::string key = "/CN=";
  const size_t at = oneline_subject.find(key);
  if (at == std::string::npos) return std::nullopt;
  const size_t from = at + key.size();
  const size_t to = oneline_subject.find('/', from);
  const std::string cn = oneline_subject.substr(from, to == std::string::npos ? std::string::npos : to - from);
  if (cn.empty()) return std::nullopt;
  return cn;
}

void AuthenticatedSenders::on_discovery(const ParticipantDiscoveryInfo& info) {
  const auto prefix = info.info.m_guid.guidPrefix;
  std::lock_guard lock(mutex_);
  switch (info.status) {
    case ParticipantDiscoveryInfo::DISCOVERED_PARTICIPANT: {
      // The first announcement is the one Fast DDS validated the identity of; a later
      // (CHANGED_QOS) announcement is not authenticated again, so it may not rename anyone.
      std::string subject;
      for (const auto& property : info.info.identity_token_.properties())
        if (property.name() == "dds.cert.sn") subject = property.value();
      announced_[prefix] = subject;
      break;
    }
    case ParticipantDiscoveryInfo::REMOVED_PARTICIPANT:
    case ParticipantDiscoveryInfo::DROPPED_PARTICIPANT:
      announced_.erase(prefix);
      authorized_.erase(prefix);
      break;
    case ParticipantDiscoveryInfo::CHANGED_QOS_PARTICIPANT: break;
  }
}

void AuthenticatedSenders::on_authentication(const ParticipantAuthenticationInfo& info) {
  std::lock_guard lock(mutex_);
  if (info.status == ParticipantAuthenticationInfo::AUTHORIZED_PARTICIPANT)
    authorized_.insert(info.guid.guidPrefix);
  else
    authorized_.erase(info.guid.guidPrefix);
}

std::optional<std::string> AuthenticatedSenders::agent_of(const GUID_t& writer) const {
  std::lock_guard lock(mutex_);
  if (!authorized_.count(writer.guidPrefix)) return std::nullopt;
  const auto it = announced_.find(writer.guidPrefix);
  if (it == announced_.end()) return std::nullopt;
  return common_name(it->second);
}

std::optional<std::string> AuthenticatedSenders::agent_of(const eprosima::fastdds::dds::SampleInfo& info) const {
  return agent_of(info.sample_identity.writer_guid());
}

size_t AuthenticatedSenders::authorized() const {
  std::lock_guard lock(mutex_);
  return authorized_.size();
}

}  // namespace argus::dds
