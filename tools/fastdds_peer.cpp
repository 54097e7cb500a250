// Interop with ROS 2's default DDS: eProsima Fast DDS 2.9 (Debian libfastrtps-dev, the DDS of
// rmw_fastrtps) on loopback. It receives controller_node's joint commands, publishes target
// observations that switch its state from `rotate` to `follow`, and asks its
// list_parameters service with rmw_fastrtps's request/reply mapping (the request's sample
// identity comes back as the reply's related sample identity).
//
//     g++ -std=c++17 -O1 tools/fastdds_peer.cpp -lfastrtps -lfastcdr -o fastdds_peer
//     fastdds_peer DOMAIN HINGES SECONDS NODE
//
// Prints a JSON summary; exit status 0 when commands of HINGES values arrived, the state
// reached `follow` and the parameter names came back on the request's identity.
// Loopback only: built-in transports off, one UDPv4 transport whitelisting 127.0.0.1, and
// 127.0.0.1 as the only initial peer (SPDP goes there instead of to multicast).
// The messages are written and read as plain CDR by hand (no fastddsgen here), with the
// ROS 2 type names, so this file is the peer's only source.

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/TopicDataType.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <fastdds/rtps/common/WriteParams.h>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <map>
#include <memory>
#include <set>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

using namespace eprosima::fastdds::dds;
using eprosima::fastrtps::rtps::IPLocator;
using eprosima::fastrtps::rtps::Locator_t;
using eprosima::fastrtps::rtps::SampleIdentity;
using eprosima::fastrtps::rtps::SerializedPayload_t;
using eprosima::fastrtps::rtps::WriteParams;

// One sample: its whole serialized payload, the 4-byte encapsulation header included.
struct Bytes {
  std::vector<uint8_t> b;
};

// A type that carries bytes as they are, under a ROS 2 DDS type name.
class RawType : public TopicDataType {
 public:
  explicit RawType(const std::string& name) {
    setName(name.c_str());
    m_typeSize = 1 << 16;
    m_isGetKeyDefined = false;
  }
  bool serialize(void* data, SerializedPayload_t* p) override {
    auto& b = static_cast<Bytes*>(data)->b;
    if (b.size() > p->max_size) return false;
    std::memcpy(p->data, b.data(), b.size());
    p->length = static_cast<uint32_t>(b.size());
    p->encapsulation = CDR_LE;
    return true;
  }
  bool deserialize(SerializedPayload_t* p, void* data) override {
    static_cast<Bytes*>(data)->b.assign(p->data, p->data + p->length);
    return true;
  }
  std::function<uint32_t()> getSerializedSizeProvider(void* data) override {
    auto n = static_cast<uint32_t>(static_cast<Bytes*>(data)->b.size());
    return [n] { return n; };
  }
  void* createData() override { return new Bytes; }
  void deleteData(void* data) override { delete static_cast<Bytes*>(data); }
  bool getKey(void*, eprosima::fastrtps::rtps::InstanceHandle_t*, bool) override { return false; }
};

// Little-endian plain CDR; alignment counts from after the encapsulation header.
struct Writer {
  std::vector<uint8_t> b{0, 1, 0, 0};
  template <class T>
  void put(T v) {
    while ((b.size() - 4) % sizeof(T)) b.push_back(0);
    auto p = reinterpret_cast<const uint8_t*>(&v);
    b.insert(b.end(), p, p + sizeof(T));
  }
  void str(const std::string& s) {
    put<uint32_t>(static_cast<uint32_t>(s.size() + 1));
    b.insert(b.end(), s.begin(), s.end());
    b.push_back(0);
  }
};

struct Reader {
  const std::vector<uint8_t>& b;
  size_t i = 4;
  template <class T>
  T get() {
    while ((i - 4) % sizeof(T)) i++;
    if (i + sizeof(T) > b.size()) throw std::runtime_error("short CDR");
    T v;
    std::memcpy(&v, b.data() + i, sizeof(T));
    i += sizeof(T);
    return v;
  }
  std::string str() {
    auto n = get<uint32_t>();
    if (n == 0 || i + n > b.size()) throw std::runtime_error("bad CDR string");
    std::string s(reinterpret_cast<const char*>(b.data() + i), n - 1);
    i += n;
    return s;
  }
  std::vector<std::string> strs() {
    std::vector<std::string> v(get<uint32_t>());
    for (auto& s : v) s = str();
    return v;
  }
};

// std_msgs/Header with a zero stamp.
void header(Writer& w, const std::string& frame) {
  w.put<int32_t>(0);
  w.put<uint32_t>(0);
  w.str(frame);
}

// The number of values of a std_msgs/Float64MultiArray (layout skipped).
size_t float64_values(const std::vector<uint8_t>& b) {
  Reader r{b};
  auto dims = r.get<uint32_t>();
  for (uint32_t d = 0; d < dims; d++) {
    r.str();
    r.get<uint32_t>();
    r.get<uint32_t>();
  }
  r.get<uint32_t>();  // data_offset
  auto n = r.get<uint32_t>();
  for (uint32_t k = 0; k < n; k++) r.get<double>();
  return n;
}

// multibrain_msgs/ControllerState's state.
std::string controller_state(const std::vector<uint8_t>& b) {
  Reader r{b};
  r.get<int32_t>();
  r.get<uint32_t>();
  r.str();
  return r.str();
}

DomainParticipant* loopback_participant(int domain) {
  DomainParticipantQos qos;
  qos.name("fastdds_peer");
  qos.transport().use_builtin_transports = false;
  auto udp = std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>();
  udp->interfaceWhiteList.push_back("127.0.0.1");
  qos.transport().user_transports.push_back(udp);
  Locator_t peer;
  IPLocator::setIPv4(peer, 127, 0, 0, 1);
  peer.port = 0;  // the well-known ports of participant ids 0-4
  qos.wire_protocol().builtin.initialPeersList.push_back(peer);
  return DomainParticipantFactory::get_instance()->create_participant(domain, qos);
}

struct Peer {
  DomainParticipant* dp;
  Publisher* pub;
  Subscriber* sub;
  DataReaderQos rq;
  DataWriterQos wq;

  explicit Peer(int domain) : dp(loopback_participant(domain)) {
    if (!dp) throw std::runtime_error("no participant");
    pub = dp->create_publisher(PUBLISHER_QOS_DEFAULT);
    sub = dp->create_subscriber(SUBSCRIBER_QOS_DEFAULT);
    // ROS 2's default profile: reliable, volatile, keep last 10.
    rq = DATAREADER_QOS_DEFAULT;
    rq.reliability().kind = RELIABLE_RELIABILITY_QOS;
    rq.durability().kind = VOLATILE_DURABILITY_QOS;
    rq.history().kind = KEEP_LAST_HISTORY_QOS;
    rq.history().depth = 10;
    wq = DATAWRITER_QOS_DEFAULT;
    wq.reliability().kind = RELIABLE_RELIABILITY_QOS;
    wq.durability().kind = VOLATILE_DURABILITY_QOS;
    wq.history().kind = KEEP_LAST_HISTORY_QOS;
    wq.history().depth = 10;
  }
  Topic* topic(const std::string& name, const std::string& type) {
    TypeSupport ts(new RawType(type));
    ts.register_type(dp);
    return dp->create_topic(name, type, TOPIC_QOS_DEFAULT);
  }
  DataReader* reader(const std::string& name, const std::string& type) {
    return sub->create_datareader(topic(name, type), rq);
  }
  DataWriter* writer(const std::string& name, const std::string& type) {
    return pub->create_datawriter(topic(name, type), wq);
  }
};

// Takes every waiting sample of `r`, calling `f(bytes, info)` on each valid one.
template <class F>
void take_all(DataReader* r, F f) {
  Bytes s;
  SampleInfo info;
  while (r->take_next_sample(&s, &info) == ReturnCode_t::RETCODE_OK) {
    if (info.valid_data) f(s.b, info);
  }
}

int main(int argc, char** argv) {
  if (argc != 5) {
    std::fprintf(stderr, "usage: fastdds_peer DOMAIN HINGES SECONDS NODE\n");
    return 2;
  }
  int domain = std::stoi(argv[1]);
  size_t hinges = std::stoul(argv[2]);
  double seconds = std::stod(argv[3]);
  std::string node = argv[4];

  Peer p(domain);
  auto commands = p.reader("rt/joint_commands", "std_msgs::msg::dds_::Float64MultiArray_");
  auto state = p.reader("rt/controller_state", "multibrain_msgs::msg::dds_::ControllerState_");
  auto target = p.writer("rt/target", "multibrain_msgs::msg::dds_::TargetObservation_");
  auto srv = "rcl_interfaces::srv::dds_::ListParameters_";
  auto request = p.writer("rq/" + node + "/list_parametersRequest", std::string(srv) + "Request_");
  auto reply = p.reader("rr/" + node + "/list_parametersReply", std::string(srv) + "Response_");

  size_t got = 0;
  std::set<size_t> sizes;
  std::set<std::string> states;
  std::vector<SampleIdentity> asked;
  std::vector<std::string> names;
  bool answered_on_identity = false;
  auto t0 = std::chrono::steady_clock::now();
  auto last_ask = t0 - std::chrono::seconds(1);
  auto done = [&] { return got >= 30 && states.count("follow") && answered_on_identity; };
  while (std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() < seconds && !done()) {
    // A target 0.05 rad to the left, 4 m away: the decision tree goes rotate -> follow.
    Writer obs;
    header(obs, "core");
    obs.put<uint8_t>(1);
    obs.put<double>(0.05);
    obs.put<double>(4.0);
    obs.put<uint8_t>(0);
    Bytes o{obs.b};
    target->write(&o);
    // list_parameters, every half second until answered: no prefixes, depth 0 (all).
    auto now = std::chrono::steady_clock::now();
    if (!answered_on_identity && now - last_ask > std::chrono::milliseconds(500)) {
      Writer q;
      q.put<uint32_t>(0);
      q.put<uint64_t>(0);
      Bytes rqst{q.b};
      WriteParams wp;
      if (request->write(&rqst, wp)) asked.push_back(wp.sample_identity());
      last_ask = now;
    }
    take_all(commands, [&](const std::vector<uint8_t>& b, const SampleInfo&) {
      got++;
      sizes.insert(float64_values(b));
    });
    take_all(state, [&](const std::vector<uint8_t>& b, const SampleInfo&) { states.insert(controller_state(b)); });
    take_all(reply, [&](const std::vector<uint8_t>& b, const SampleInfo& info) {
      for (auto& id : asked) {
        if (info.related_sample_identity == id) {
          Reader r{b};
          names = r.strs();
          answered_on_identity = true;
        }
      }
    });
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  bool ok = done() && sizes == std::set<size_t>{hinges};
  std::printf("{\"commands\": %zu, \"sizes\": [", got);
  const char* sep = "";
  for (auto s : sizes) std::printf("%s%zu", sep, s), sep = ", ";
  std::printf("], \"states\": [");
  sep = "";
  for (auto& s : states) std::printf("%s\"%s\"", sep, s.c_str()), sep = ", ";
  std::printf("], \"requests\": %zu, \"parameters\": [", asked.size());
  sep = "";
  for (auto& s : names) std::printf("%s\"%s\"", sep, s.c_str()), sep = ", ";
  // How many of the node's writers each reader matched (for a failure's diagnosis).
  SubscriptionMatchedStatus mc, ms;
  commands->get_subscription_matched_status(mc);
  state->get_subscription_matched_status(ms);
  std::printf("], \"matched\": [%d, %d]", mc.total_count, ms.total_count);
  std::printf(", \"ok\": %s}\n", ok ? "true" : "false");
  p.dp->delete_contained_entities();
  DomainParticipantFactory::get_instance()->delete_participant(p.dp);
  return ok ? 0 : 1;
}
