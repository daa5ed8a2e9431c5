// A small RAII layer over the Cyclone DDS C API. Not for the real-time thread: constructors throw.
#pragma once
#include <dds/dds.h>

#include <cstddef>
#include <stdexcept>
#include <string>
#include <utility>

#include "skinwbc/msg/topics.hpp"

namespace skinwbc::io::dds {

class Error : public std::runtime_error {
 public:
  Error(const std::string& what, dds_return_t rc) : std::runtime_error(what + ": " + dds_strretcode(rc)), code(rc) {}
  dds_return_t code;
};

// Copies into a bounded IDL string (char[N + 1]); truncates and always terminates.
template <std::size_t N>
void set_string(char (&dst)[N], const char* src) {
  std::size_t i = 0;
  for (; i + 1 < N && src[i]; ++i) dst[i] = src[i];
  dst[i] = '\0';
}

inline dds_entity_t check(dds_entity_t e, const char* what) {
  if (e < 0) throw Error(what, e);
  return e;
}

// Owns one DDS entity (and, through DDS, its children).
class Entity {
 public:
  Entity() = default;
  explicit Entity(dds_entity_t e) : e_(e) {}
  Entity(Entity&& o) noexcept : e_(std::exchange(o.e_, 0)) {}
  Entity& operator=(Entity&& o) noexcept {
    if (this != &o) {
      reset();
      e_ = std::exchange(o.e_, 0);
    }
    return *this;
  }
  Entity(const Entity&) = delete;
  Entity& operator=(const Entity&) = delete;
  ~Entity() { reset(); }
  dds_entity_t get() const { return e_; }

 private:
  void reset() {
    if (e_ > 0) dds_delete(e_);
    e_ = 0;
  }
  dds_entity_t e_ = 0;
};

// QoS policies used by skinwbc: reliable for commands and references, best-effort keep-last for
// high-rate streams.
class Qos {
 public:
  static Qos reliable(int depth = 16) {
    Qos q;
    dds_qset_reliability(q.q_, DDS_RELIABILITY_RELIABLE, DDS_MSECS(100));
    dds_qset_history(q.q_, DDS_HISTORY_KEEP_LAST, depth);
    return q;
  }
  static Qos best_effort(int depth = 1) {
    Qos q;
    dds_qset_reliability(q.q_, DDS_RELIABILITY_BEST_EFFORT, 0);
    dds_qset_history(q.q_, DDS_HISTORY_KEEP_LAST, depth);
    return q;
  }
  Qos(Qos&& o) noexcept : q_(std::exchange(o.q_, nullptr)) {}
  Qos(const Qos&) = delete;
  Qos& operator=(const Qos&) = delete;
  Qos& operator=(Qos&&) = delete;
  ~Qos() {
    if (q_) dds_delete_qos(q_);
  }
  const dds_qos_t* get() const { return q_; }

 private:
  Qos() : q_(dds_create_qos()) {}
  dds_qos_t* q_;
};

class Participant {
 public:
  explicit Participant(dds_domainid_t domain = DDS_DOMAIN_DEFAULT)
      : e_(check(dds_create_participant(domain, nullptr, nullptr), "dds_create_participant")) {}
  dds_entity_t get() const { return e_.get(); }

 private:
  Entity e_;
};

template <class T>
class Writer {
 public:
  Writer(const Participant& p, const Qos& qos)
      : topic_(check(dds_create_topic(p.get(), msg::Topic<T>::descriptor(), msg::Topic<T>::name, qos.get(), nullptr), "dds_create_topic")),
        writer_(check(dds_create_writer(p.get(), topic_.get(), qos.get(), nullptr), "dds_create_writer")) {}
  // Returns false when DDS refused the sample (never throws: usable from a publishing loop).
  bool write(const T& sample) { return dds_write(writer_.get(), &sample) == DDS_RETCODE_OK; }
  int matched() const {
    dds_publication_matched_status_t s{};
    dds_get_publication_matched_status(writer_.get(), &s);
    return static_cast<int>(s.current_count);
  }
  bool wait_for_acks(dds_duration_t timeout) { return dds_wait_for_acks(writer_.get(), timeout) == DDS_RETCODE_OK; }

 private:
  Entity topic_;
  Entity writer_;
};

template <class T>
class Reader {
 public:
  Reader(const Participant& p, const Qos& qos)
      : topic_(check(dds_create_topic(p.get(), msg::Topic<T>::descriptor(), msg::Topic<T>::name, qos.get(), nullptr), "dds_create_topic")),
        reader_(check(dds_create_reader(p.get(), topic_.get(), qos.get(), nullptr), "dds_create_reader")) {}

  // Takes up to `max` samples and calls fn(const T&) for each valid one. Returns how many.
  template <class Fn>
  int take_each(Fn&& fn, int max = 16) {
    constexpr int kBatch = 16;
    void* samples[kBatch] = {};
    dds_sample_info_t infos[kBatch];
    const int n =
        dds_take(reader_.get(), samples, infos, static_cast<size_t>(max < kBatch ? max : kBatch), static_cast<uint32_t>(max < kBatch ? max : kBatch));
    if (n < 0) throw Error("dds_take", n);
    int valid = 0;
    for (int i = 0; i < n; ++i) {
      if (!infos[i].valid_data) continue;
      fn(*static_cast<const T*>(samples[i]));
      ++valid;
    }
    if (n > 0) dds_return_loan(reader_.get(), samples, n);
    return valid;
  }
  dds_entity_t get() const { return reader_.get(); }

 private:
  Entity topic_;
  Entity reader_;
};

}  // namespace skinwbc::io::dds
