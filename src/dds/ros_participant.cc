#include "dds/ros_participant.h"

#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>
#include <fmt/format.h>

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TopicDataType.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <map>
#include <thread>

#include "common/input_error.h"
#include "io/ros2_names.h"

namespace slipstream::dds {
namespace fdds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;

int DomainIdFromEnvironment() {
  const char* value = std::getenv("ROS_DOMAIN_ID");
  if (value == nullptr || *value == '\0') return 0;
  char* end = nullptr;
  const long id = std::strtol(value, &end, 10);
  if (*end != '\0' || id < 0 || id > 232) {
    throw InputError(fmt::format("ROS_DOMAIN_ID: '{}' is not an integer 0..232", value));
  }
  return static_cast<int>(id);
}

namespace {

// A sample is the message's CDR bytes, encapsulation header included, exactly as the recorder
// encoded them: serializing and deserializing are copies. Written samples point at the caller's
// bytes; read ones own theirs. ROS types are keyless.
struct CdrSample {
  const std::vector<std::uint8_t>* cdr = nullptr;
  std::vector<std::uint8_t> received;
};

class CdrType : public fdds::TopicDataType {
 public:
  explicit CdrType(const std::string& dds_type_name) {
    setName(dds_type_name.c_str());
    // What the payload pool preallocates; bigger samples reallocate (the writers' memory policy).
    m_typeSize = 1024;
    m_isGetKeyDefined = false;
    // As rmw_fastrtps: announce no type object, so that peers match by type name (interop §3).
    auto_fill_type_object(false);
    auto_fill_type_information(false);
  }
  bool serialize(void* data, rtps::SerializedPayload_t* payload) override {
    const std::vector<std::uint8_t>& cdr = *static_cast<CdrSample*>(data)->cdr;
    if (cdr.size() < 4 || payload->max_size < cdr.size()) return false;
    std::memcpy(payload->data, cdr.data(), cdr.size());
    payload->length = static_cast<std::uint32_t>(cdr.size());
    payload->encapsulation = CDR_LE;
    return true;
  }
  bool deserialize(rtps::SerializedPayload_t* payload, void* data) override {
    auto* sample = static_cast<CdrSample*>(data);
    sample->received.assign(payload->data, payload->data + payload->length);
    return true;
  }
  std::function<std::uint32_t()> getSerializedSizeProvider(void* data) override {
    const std::size_t size = static_cast<CdrSample*>(data)->cdr->size();
    return [size] { return static_cast<std::uint32_t>(size); };
  }
  void* createData() override { return new CdrSample(); }
  void deleteData(void* data) override { delete static_cast<CdrSample*>(data); }
  bool getKey(void*, rtps::InstanceHandle_t*, bool) override { return false; }
};

class MatchCounter : public fdds::DataWriterListener {
 public:
  void on_publication_matched(fdds::DataWriter*,
                              const fdds::PublicationMatchedStatus& status) override {
    matched.store(status.current_count);
  }
  std::atomic<int> matched{0};
};

class ReaderMatchCounter : public fdds::DataReaderListener {
 public:
  void on_subscription_matched(fdds::DataReader*,
                               const fdds::SubscriptionMatchedStatus& status) override {
    matched.store(status.current_count);
  }
  std::atomic<int> matched{0};
};

// The policies of a ROS profile, on a writer's or a reader's QoS.
template <typename Qos>
void SetProfile(Qos& qos, QosProfile profile) {
  // Every policy set: Fast-DDS's own writer default is transient local, ROS's is volatile.
  qos.reliability().kind = fdds::RELIABLE_RELIABILITY_QOS;
  qos.durability().kind = fdds::VOLATILE_DURABILITY_QOS;
  qos.history().kind = fdds::KEEP_LAST_HISTORY_QOS;
  qos.history().depth = 10;
  switch (profile) {
    case QosProfile::kDefault:
      break;
    case QosProfile::kSensorData:
      qos.reliability().kind = fdds::BEST_EFFORT_RELIABILITY_QOS;
      qos.history().depth = 5;
      break;
    case QosProfile::kClock:
      qos.reliability().kind = fdds::BEST_EFFORT_RELIABILITY_QOS;
      qos.history().depth = 1;
      break;
    case QosProfile::kTf:
      qos.history().depth = 100;
      break;
    case QosProfile::kTfStatic:
      qos.durability().kind = fdds::TRANSIENT_LOCAL_DURABILITY_QOS;
      qos.history().depth = 1;
      break;
  }
  qos.data_sharing().off();
}

fdds::DataWriterQos WriterQos(const fdds::Publisher& publisher, QosProfile profile) {
  fdds::DataWriterQos qos = publisher.get_default_datawriter_qos();
  SetProfile(qos, profile);
  // A PointCloud2 is ~100 kB to a few MB: grow the preallocated payloads as needed, and send
  // fragments from the writer's thread-free flow (synchronous publishing fragments in 2.9).
  qos.endpoint().history_memory_policy = rtps::PREALLOCATED_WITH_REALLOC_MEMORY_MODE;
  return qos;
}

fdds::DataReaderQos ReaderQos(const fdds::Subscriber& subscriber, QosProfile profile) {
  fdds::DataReaderQos qos = subscriber.get_default_datareader_qos();
  SetProfile(qos, profile);
  qos.endpoint().history_memory_policy = rtps::PREALLOCATED_WITH_REALLOC_MEMORY_MODE;
  return qos;
}

}  // namespace

struct RosParticipant::Impl {
  fdds::DomainParticipant* participant = nullptr;
  fdds::Publisher* publisher = nullptr;
  struct Writer {
    std::string type;
    fdds::Topic* topic = nullptr;
    fdds::DataWriter* writer = nullptr;
    std::unique_ptr<MatchCounter> listener;
    bool reliable = true;
  };
  std::vector<Writer> writers;
  fdds::Subscriber* subscriber = nullptr;
  struct Reader {
    fdds::DataReader* reader = nullptr;
    std::unique_ptr<ReaderMatchCounter> listener;
    CdrSample sample;
  };
  std::vector<Reader> readers;
  fdds::Topic* TopicFor(std::string_view ros_topic, const ros2::MessageType& type);
  std::map<std::string, fdds::Topic*, std::less<>> topics;
  std::map<std::string, fdds::TypeSupport, std::less<>> types;
};

RosParticipant::RosParticipant(const ParticipantOptions& options)
    : impl_(std::make_unique<Impl>()), domain_id_(options.domain_id) {
  fdds::DomainParticipantFactory* factory = fdds::DomainParticipantFactory::get_instance();
  fdds::DomainParticipantQos qos = factory->get_default_participant_qos();
  qos.name(options.name);
  // What ROS 2 participants announce; receivers register the participant by it (interop §6).
  const std::string enclave = "enclave=/;";
  qos.user_data().data_vec(std::vector<rtps::octet>(enclave.begin(), enclave.end()));
  qos.transport().use_builtin_transports = false;
  qos.transport().user_transports.push_back(
      std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>());
  // The multicast group (the default initial peer) plus the unicast discovery ports of
  // participants 0-3 on this host (port 0 expands to them): discovery without multicast on lo.
  rtps::Locator_t multicast;
  eprosima::fastrtps::rtps::IPLocator::setIPv4(multicast, 239, 255, 0, 1);
  multicast.port = static_cast<std::uint32_t>(7400 + 250 * options.domain_id);
  rtps::Locator_t local;
  eprosima::fastrtps::rtps::IPLocator::setIPv4(local, 127, 0, 0, 1);
  local.port = 0;
  qos.wire_protocol().builtin.initialPeersList.push_back(multicast);
  qos.wire_protocol().builtin.initialPeersList.push_back(local);
  impl_->participant =
      factory->create_participant(static_cast<fdds::DomainId_t>(options.domain_id), qos);
  if (impl_->participant == nullptr) {
    throw InputError(
        fmt::format("ros2: no DDS participant on domain {} (ROS_DOMAIN_ID)", options.domain_id));
  }
  impl_->publisher = impl_->participant->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
}

RosParticipant::~RosParticipant() {
  if (impl_->participant == nullptr) return;
  impl_->participant->delete_contained_entities();
  fdds::DomainParticipantFactory::get_instance()->delete_participant(impl_->participant);
}

fdds::Topic* RosParticipant::Impl::TopicFor(std::string_view ros_topic,
                                            const ros2::MessageType& type) {
  const std::string topic_name = ros2::DdsTopicName(ros_topic, "ros2 topic");
  const std::string type_name = ros2::DdsTypeName(type.name);
  if (types.find(type_name) == types.end()) {
    fdds::TypeSupport support(new CdrType(type_name));
    support.register_type(participant);
    types.emplace(type_name, support);
  }
  if (const auto it = topics.find(topic_name); it != topics.end()) {
    if (it->second->get_type_name() != type_name) {
      throw InputError(fmt::format("ros2: topic '{}' is {}, not {}", ros_topic,
                                   it->second->get_type_name(), type_name));
    }
    return it->second;
  }
  fdds::Topic* topic = participant->create_topic(topic_name, type_name, fdds::TOPIC_QOS_DEFAULT);
  topics.emplace(topic_name, topic);
  return topic;
}

int RosParticipant::AddWriter(std::string_view ros_topic, const ros2::MessageType& type,
                              QosProfile qos) {
  fdds::Topic* topic = impl_->TopicFor(ros_topic, type);
  const std::string type_name = ros2::DdsTypeName(type.name);
  Impl::Writer w;
  w.type = type_name;
  w.topic = topic;
  w.listener = std::make_unique<MatchCounter>();
  const fdds::DataWriterQos writer_qos = WriterQos(*impl_->publisher, qos);
  w.reliable = writer_qos.reliability().kind == fdds::RELIABLE_RELIABILITY_QOS;
  w.writer = impl_->publisher->create_datawriter(topic, writer_qos, w.listener.get());
  if (w.writer == nullptr) {
    throw InputError(fmt::format("ros2: no DDS writer for topic '{}'", ros_topic));
  }
  impl_->writers.push_back(std::move(w));
  return static_cast<int>(impl_->writers.size()) - 1;
}

int RosParticipant::AddReader(std::string_view ros_topic, const ros2::MessageType& type,
                              QosProfile qos) {
  fdds::Topic* topic = impl_->TopicFor(ros_topic, type);
  if (impl_->subscriber == nullptr) {
    impl_->subscriber = impl_->participant->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
  }
  Impl::Reader r;
  r.listener = std::make_unique<ReaderMatchCounter>();
  r.reader = impl_->subscriber->create_datareader(topic, ReaderQos(*impl_->subscriber, qos),
                                                  r.listener.get());
  if (r.reader == nullptr) {
    throw InputError(fmt::format("ros2: no DDS reader for topic '{}'", ros_topic));
  }
  impl_->readers.push_back(std::move(r));
  return static_cast<int>(impl_->readers.size()) - 1;
}

std::optional<std::vector<std::uint8_t>> RosParticipant::Take(int reader, double timeout) {
  Impl::Reader& r = impl_->readers.at(static_cast<std::size_t>(reader));
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout);
  for (;;) {
    fdds::SampleInfo info;
    while (r.reader->take_next_sample(&r.sample, &info) ==
           eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
      if (info.valid_data) return std::move(r.sample.received);
    }
    const double left =
        std::chrono::duration<double>(until - std::chrono::steady_clock::now()).count();
    if (left <= 0.0) return std::nullopt;
    const auto whole = static_cast<std::int32_t>(left);
    r.reader->wait_for_unread_message(
        eprosima::fastrtps::Duration_t(whole, static_cast<std::uint32_t>((left - whole) * 1e9)));
  }
}

bool RosParticipant::WaitAcknowledged(int writer, double timeout) {
  const Impl::Writer& w = impl_->writers.at(static_cast<std::size_t>(writer));
  const auto whole = static_cast<std::int32_t>(timeout);
  return w.writer->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(
             whole, static_cast<std::uint32_t>((timeout - whole) * 1e9))) ==
         eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK;
}

int RosParticipant::MatchedWriters(int reader) const {
  return impl_->readers.at(static_cast<std::size_t>(reader)).listener->matched.load();
}

bool RosParticipant::Write(int writer, const std::vector<std::uint8_t>& cdr) {
  CdrSample sample;
  sample.cdr = &cdr;
  return impl_->writers.at(static_cast<std::size_t>(writer)).writer->write(&sample);
}

int RosParticipant::MatchedReaders(int writer) const {
  return impl_->writers.at(static_cast<std::size_t>(writer)).listener->matched.load();
}

int RosParticipant::MatchedReadersTotal() const {
  int total = 0;
  for (const Impl::Writer& w : impl_->writers) total += w.listener->matched.load();
  return total;
}

void RosParticipant::Flush(double timeout) {
  const auto whole = static_cast<std::int32_t>(timeout);
  const auto nanos = static_cast<std::uint32_t>((timeout - whole) * 1e9);
  for (const Impl::Writer& w : impl_->writers) {
    if (w.reliable && w.listener->matched.load() > 0) {
      w.writer->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(whole, nanos));
    }
  }
}

DdsSink::DdsSink(RosParticipant& participant, double realtime, bool clock)
    : participant_(&participant), realtime_(realtime) {
  if (clock) clock_ = participant_->AddWriter("/clock", ros2::ClockType(), QosProfile::kClock);
}

int DdsSink::Advertise(std::string_view topic, const ros2::MessageType& type, QosProfile qos) {
  return participant_->AddWriter(topic, type, qos);
}

void DdsSink::Publish(int topic, double stamp, const std::vector<std::uint8_t>& cdr) {
  using Clock = std::chrono::steady_clock;
  const auto now_ns = [] {
    return std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now().time_since_epoch())
        .count();
  };
  if (!started_) {
    started_ = true;
    start_ns_ = now_ns() - static_cast<std::int64_t>(realtime_ > 0.0 ? stamp / realtime_ * 1e9 : 0);
  }
  if (realtime_ > 0.0) {
    const auto due = start_ns_ + static_cast<std::int64_t>(stamp / realtime_ * 1e9);
    const std::int64_t wait = due - now_ns();
    if (wait > 0) std::this_thread::sleep_for(std::chrono::nanoseconds(wait));
  }
  if (clock_ >= 0 && stamp > clock_stamp_) {
    clock_stamp_ = stamp;
    ros2::EncodeClock(clock_cdr_, stamp);
    participant_->Write(clock_, clock_cdr_.buffer());
  }
  participant_->Write(topic, cdr);
  ++published_;
}

bool DdsSink::WaitForSubscriber(double timeout) const {
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout);
  while (participant_->MatchedReadersTotal() == 0) {
    if (std::chrono::steady_clock::now() >= until) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return true;
}

}  // namespace slipstream::dds
