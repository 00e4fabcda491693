#include "middleware/dds_entity.hpp"

#include <cmath>
#include <vector>

#include <dds/ddsi/ddsi_serdata.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>

#include "middleware/dds_security.hpp"

namespace gw::dds {

dds_return_t check(dds_return_t rc, const std::string& what) {
  if (rc == DDS_RETCODE_NOT_ALLOWED_BY_SECURITY)
    throw DdsError(what + ": " + dds_strretcode(rc) + " (the enclave's signed permissions do not allow it)");
  if (rc < 0) throw DdsError(what + ": " + dds_strretcode(rc));
  return rc;
}

Entity::~Entity() {
  if (h_ > 0) dds_delete(h_);
}

Entity& Entity::operator=(Entity&& o) noexcept {
  if (this != &o) {
    if (h_ > 0) dds_delete(h_);
    h_ = o.h_;
    o.h_ = 0;
  }
  return *this;
}

namespace {

/// Owns a dds_qos_t.
struct Qos {
  dds_qos_t* q = dds_create_qos();
  ~Qos() { dds_delete_qos(q); }
};

void applyProfile(dds_qos_t* q, QosProfile p) {
  dds_qset_durability(q, DDS_DURABILITY_VOLATILE);
  if (p == QosProfile::Commands) {
    dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, DDS_MSECS(100));
    dds_qset_history(q, DDS_HISTORY_KEEP_LAST, 10);
  } else {
    dds_qset_reliability(q, DDS_RELIABILITY_BEST_EFFORT, 0);
    dds_qset_history(q, DDS_HISTORY_KEEP_LAST, 5);
  }
}

Entity makeTopic(const Participant& p, const dds_topic_descriptor_t* type, const std::string& name) {
  return Entity(check(dds_create_topic(p.handle(), type, name.c_str(), nullptr, nullptr),
                      "cannot create DDS topic '" + name + "'"));
}

}  // namespace

constexpr const char* kIdentityPrefix = "gw.identity=";

Participant::Participant(int domain_id) : Participant(domain_id, LinkSecurity{}) {}

Participant::Participant(int domain_id, const LinkSecurity& sec) : domain_(domain_id) {
  const int max_id = sec.secured() ? 230 : 232;  // Cyclone's access control: 0..230
  if (domain_id < 0 || domain_id > max_id)
    throw DdsError("DDS domain id " + std::to_string(domain_id) + " is out of range 0.." +
                   std::to_string(max_id) + (sec.secured() ? " (DDS Security)" : ""));
  identity_ = sec.secured() ? sec.subject() : "unauthenticated (pid " + std::to_string(::getpid()) + ")";
  Qos q;
  sec.applyTo(q.q);
  const dds_entity_t h = dds_create_participant(static_cast<dds_domainid_t>(domain_id), q.q, nullptr);
  if (h < 0 && sec.secured())
    throw DdsError("cannot join DDS domain " + std::to_string(domain_id) +
                   " with DDS Security: " + dds_strretcode(h) + " (Cyclone's log above says why)");
  e_ = Entity(check(h, "cannot join DDS domain " + std::to_string(domain_id)));
}

Writer::Writer(const Participant& p, const dds_topic_descriptor_t* type, const std::string& topic_name,
               QosProfile qos)
    : topic_(makeTopic(p, type, topic_name)), topic_name_(topic_name) {
  Qos q;
  applyProfile(q.q, qos);
  const std::string id = kIdentityPrefix + p.identity();
  dds_qset_userdata(q.q, id.data(), id.size());
  writer_ = Entity(check(dds_create_writer(p.handle(), topic_.handle(), q.q, nullptr),
                         "cannot create DDS writer on '" + topic_name + "'"));
}

void Writer::write(const void* sample) {
  check(dds_write(writer_.handle(), sample), "cannot write on '" + topic_name_ + "'");
}

std::uint32_t Writer::matchedReaders() const {
  dds_publication_matched_status_t st{};
  check(dds_get_publication_matched_status(writer_.handle(), &st),
        "publication status of '" + topic_name_ + "'");
  return st.current_count;
}

Reader::Reader(const Participant& p, const dds_topic_descriptor_t* type, const std::string& topic_name,
               QosProfile qos)
    : topic_(makeTopic(p, type, topic_name)), topic_name_(topic_name) {
  Qos q;
  applyProfile(q.q, qos);
  reader_ = Entity(check(dds_create_reader(p.handle(), topic_.handle(), q.q, nullptr),
                         "cannot create DDS reader on '" + topic_name + "'"));
  waitset_ = Entity(check(dds_create_waitset(p.handle()), "cannot create a DDS waitset"));
  readcond_ = Entity(check(dds_create_readcondition(reader_.handle(), DDS_ANY_STATE), "read condition"));
  check(dds_waitset_attach(waitset_.handle(), readcond_.handle(), 0), "waitset attach");
}

int Reader::take(const std::function<void(const void*, const dds_sample_info_t&)>& fn) {
  constexpr int kBatch = 16;
  int total = 0;
  for (;;) {
    void* samples[kBatch] = {nullptr};
    dds_sample_info_t infos[kBatch];
    const dds_return_t n = check(dds_take(reader_.handle(), samples, infos, kBatch, kBatch),
                                 "cannot take from '" + topic_name_ + "'");
    for (int i = 0; i < n; ++i)
      if (infos[i].valid_data) {
        fn(samples[i], infos[i]);
        ++total;
      }
    if (n > 0) dds_return_loan(reader_.handle(), samples, n);
    if (n < kBatch) return total;
  }
}

std::vector<std::vector<unsigned char>> Reader::takeSerialized() {
  std::vector<std::vector<unsigned char>> out;
  for (;;) {
    struct ddsi_serdata* d[16];
    dds_sample_info_t infos[16];
    const dds_return_t n = check(dds_takecdr(reader_.handle(), d, 16, infos, DDS_ANY_STATE),
                                 "cannot take serialized data from '" + topic_name_ + "'");
    for (int i = 0; i < n; ++i) {
      if (infos[i].valid_data) {
        std::vector<unsigned char> bytes(ddsi_serdata_size(d[i]));
        ddsi_serdata_to_ser(d[i], 0, bytes.size(), bytes.data());
        out.push_back(std::move(bytes));
      }
      ddsi_serdata_unref(d[i]);
    }
    if (n < 16) return out;
  }
}

bool Reader::waitForData(double timeout_s) {
  const dds_duration_t t = timeout_s <= 0 ? 0 : static_cast<dds_duration_t>(std::llround(timeout_s * 1e9));
  return check(dds_waitset_wait(waitset_.handle(), nullptr, 0, t), "wait on '" + topic_name_ + "'") > 0;
}

std::uint32_t Reader::matchedWriters() const {
  dds_subscription_matched_status_t st{};
  check(dds_get_subscription_matched_status(reader_.handle(), &st),
        "subscription status of '" + topic_name_ + "'");
  return st.current_count;
}

std::vector<dds_instance_handle_t> Reader::matchedPublications() const {
  dds_instance_handle_t h[64];
  const dds_return_t n = check(dds_get_matched_publications(reader_.handle(), h, 64),
                               "matched publications of '" + topic_name_ + "'");
  return std::vector<dds_instance_handle_t>(h, h + std::min<dds_return_t>(n, 64));
}

Reader::WriterInfo Reader::writerInfo(dds_instance_handle_t publication) const {
  dds_builtintopic_endpoint_t* e = dds_get_matched_publication_data(reader_.handle(), publication);
  if (!e) return {};
  void* data = nullptr;
  std::size_t size = 0;
  std::string id;
  if (e->qos && dds_qget_userdata(e->qos, &data, &size) && data) {
    id.assign(static_cast<const char*>(data), size);
    dds_free(data);
  }
  char guid[40];
  for (int i = 0; i < 16; ++i) std::snprintf(guid + 2 * i, 3, "%02x", e->participant_key.v[i]);
  dds_builtintopic_free_endpoint(e);
  const std::string prefix = kIdentityPrefix;
  if (id.rfind(prefix, 0) == 0)
    id.erase(0, prefix.size());
  else
    id = "participant " + std::string(guid);
  return {guid, id};
}

}  // namespace gw::dds
