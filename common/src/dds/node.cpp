#include "argus/dds/node.hpp"

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>

namespace argus::dds {

using namespace eprosima::fastdds::dds;

Node::Node(int domain, const std::string& name, const std::string& profile) : name_(name) {
  if (domain < 0 || domain > 232) throw ArgusError("DDS: domain id must be in [0, 232] (got " + std::to_string(domain) + ")");
  auto* factory = DomainParticipantFactory::get_instance();
  if (!profile.empty()) {
    if (factory->load_XML_profiles_file(profile) != ReturnCode_t::RETCODE_OK)
      throw ArgusError("DDS: cannot load the XML profile file " + profile);
    participant_ = factory->create_participant_with_profile(static_cast<DomainId_t>(domain), "argus");
  } else {
    DomainParticipantQos qos = PARTICIPANT_QOS_DEFAULT;
    qos.name(name);
    participant_ = factory->create_participant(static_cast<DomainId_t>(domain), qos);
  }
  if (!participant_) throw ArgusError("DDS: cannot create the participant of " + name + " on domain " + std::to_string(domain));
  publisher_ = participant_->create_publisher(PUBLISHER_QOS_DEFAULT);
  subscriber_ = participant_->create_subscriber(SUBSCRIBER_QOS_DEFAULT);
  if (!publisher_ || !subscriber_) {
    participant_->delete_contained_entities();
    factory->delete_participant(participant_);
    throw ArgusError("DDS: cannot create the publisher/subscriber of " + name);
  }
}

Node::~Node() {
  // Readers and writers, then publisher and subscriber, then topics: all contained entities.
  participant_->delete_contained_entities();
  DomainParticipantFactory::get_instance()->delete_participant(participant_);
}

Topic* Node::make_topic(const std::string& name, TypeSupport type, const std::string& type_name) {
  if (auto it = topics_.find(name); it != topics_.end()) return it->second;
  if (!participant_->find_type(type_name).empty() || type.register_type(participant_) == ReturnCode_t::RETCODE_OK) {
    Topic* topic = participant_->create_topic(name, type_name, TOPIC_QOS_DEFAULT);
    if (!topic) throw ArgusError("DDS: " + name_ + " cannot create topic " + name);
    topics_[name] = topic;
    return topic;
  }
  throw ArgusError("DDS: " + name_ + " cannot register type " + type_name);
}

namespace {

template <typename Qos>
void set_protocol_qos(Qos& qos, Durability durability) {
  qos.reliability().kind = RELIABLE_RELIABILITY_QOS;
  // Instances are keyed by agent or sensor name: Fast DDS's default of 10 instances per
  // reader would silently drop the status of the 11th agent.
  constexpr int kInstances = 1024;
  if (durability == Durability::kTransientLocal) {
    qos.durability().kind = TRANSIENT_LOCAL_DURABILITY_QOS;
    qos.history().kind = KEEP_LAST_HISTORY_QOS;
    qos.history().depth = 1;
    qos.resource_limits().max_instances = kInstances;
    qos.resource_limits().max_samples_per_instance = 1;
    qos.resource_limits().max_samples = kInstances;
  } else {
    // KEEP_ALL: a lockstep round never loses a sample. Fast DDS caps an instance at 400
    // samples by default: raise the caps (a writer's history only holds what its readers
    // have not acknowledged yet, so this bounds nothing that grows).
    qos.durability().kind =
        durability == Durability::kDurableHistory ? TRANSIENT_LOCAL_DURABILITY_QOS : VOLATILE_DURABILITY_QOS;
    qos.history().kind = KEEP_ALL_HISTORY_QOS;
    qos.resource_limits().max_instances = kInstances;
    qos.resource_limits().max_samples_per_instance = 10000;
    qos.resource_limits().max_samples = kInstances * 10000;
  }
}

}  // namespace

DataWriter* Node::writer(Topic* topic, Durability durability) {
  DataWriterQos qos = publisher_->get_default_datawriter_qos();
  set_protocol_qos(qos, durability);
  // Heartbeat every 50 ms (Fast DDS: 3 s), so readers acknowledge and histories drain.
  qos.reliable_writer_qos().times.heartbeatPeriod = eprosima::fastrtps::Duration_t(0, 50000000);
  DataWriter* w = publisher_->create_datawriter(topic, qos);
  if (!w) throw ArgusError("DDS: " + name_ + " cannot create a writer on " + topic->get_name());
  return w;
}

DataReader* Node::reader(Topic* topic, Durability durability, DataReaderListener* listener) {
  DataReaderQos qos = subscriber_->get_default_datareader_qos();
  set_protocol_qos(qos, durability);
  DataReader* r = subscriber_->create_datareader(topic, qos, listener);
  if (!r) throw ArgusError("DDS: " + name_ + " cannot create a reader on " + topic->get_name());
  return r;
}

int matched(DataWriter* writer) {
  PublicationMatchedStatus status;
  writer->get_publication_matched_status(status);
  return status.current_count;
}

int matched(DataReader* reader) {
  SubscriptionMatchedStatus status;
  reader->get_subscription_matched_status(status);
  return status.current_count;
}

}  // namespace argus::dds
