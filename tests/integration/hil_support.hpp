// Helpers of the hardware-in-the-loop tests: real child processes (aloftd, aloft-sim, aloft-bench,
// aloft-mavlink),
// a probe on their LCM bus that records what they publish and can publish anything itself, key
// files, and a watch on the machine's own scheduling stalls.
#pragma once

#include "aloft/belief_t.hpp"
#include "aloft/command_t.hpp"
#include "aloft/mavlink_status_t.hpp"
#include "aloft/plan_t.hpp"
#include "aloft/score_t.hpp"
#include "aloft/status_t.hpp"
#include "aloft/vehicle_state_t.hpp"

#include "bus_key.hpp"

#include "lcm_codec.hpp"
#include "signature.hpp"
#include "signed_bus.hpp"

#include <lcm/lcm-cpp.hpp>

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

namespace aloft::hil {

// A child process with stdout and stderr in files; killed (SIGKILL) and reaped on destruction.
class ChildProcess {
 public:
  ChildProcess(const std::vector<std::string>& argv, const std::string& output_prefix);
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  void send(int signal);
  // The exit status (or 128 + signal) once it has ended within timeout_s; nothing if still running.
  std::optional<int> wait(double timeout_s);
  std::string stdout_text() const;
  std::string stderr_text() const;

 private:
  int pid_ = -1;
  std::optional<int> status_;
  std::string out_file_, err_file_;
};

struct Timed {
  double wall_s = 0.0;  // steady clock seconds at reception
};
struct TimedVehicle : Timed {
  vehicle_state_t state;
};
struct TimedStatus : Timed {
  status_t status;
};
struct TimedBelief : Timed {
  belief_t belief;
};
// The figures of one ALOFT_PLAN (the problem and the sequence are not kept).
struct TimedPlan : Timed {
  std::int64_t sequence = 0;
  double plan_time_ms = 0.0, deadline_ms = 0.0;
  std::int32_t depth_reached = 0, n_points = 0, growth_stop = 0;
};

// Listens on `url` in its own thread from construction to destruction.
class BusProbe {
 public:
  explicit BusProbe(const std::string& url);
  ~BusProbe();

  std::vector<TimedVehicle> vehicles() const;
  std::vector<TimedStatus> statuses() const;
  std::optional<score_t> last_score() const;
  std::optional<TimedBelief> last_belief() const;
  std::optional<double> last_command_wall_s() const;
  std::vector<TimedPlan> plans() const;
  // The last ALOFT_MAVLINK_STATUS (aloft-mavlink's health).
  std::optional<mavlink_status_t> last_mavlink_status() const;
  // The bytes of the last ALOFT_VEHICLE_STATE as they came, a signature trailer included (to
  // replay them).
  std::optional<std::vector<std::uint8_t>> last_vehicle_bytes() const;
  // Sends `bytes` as they are: unsigned, or a capture replayed.
  void publish_raw(const std::string& channel, const std::vector<std::uint8_t>& bytes);
  // Sends `bytes` signed with `key` (the bus's, or another for an attack) as link `link_id`,
  // timestamped now (bus/signature.hpp).
  void publish_signed(const std::string& channel, const std::vector<std::uint8_t>& bytes,
                      const bus::BusKey& key, std::uint8_t link_id = bus::kLinkTestProbe);

  // Polls `condition` every 10 ms until it holds or timeout_s passes; returns whether it held.
  static bool wait_for(const std::function<bool()>& condition, double timeout_s);

 private:
  // Each message as aloft's programs read it: a signature trailer cut off (unchecked), then
  // exactly one encoding of Message (bus/lcm_codec.hpp); what does not decode is ignored.
  template <typename Message, void (BusProbe::*On)(const Message&)>
  static void on_decoded(const lcm::ReceiveBuffer* buffer, const std::string&, BusProbe* self) {
    const auto* data = static_cast<const std::uint8_t*>(buffer->data);
    const bus::DecodeResult<Message> decoded =
        bus::decode<Message>(data, bus::payload_size_bytes({data, buffer->data_size}));
    if (decoded) (self->*On)(*decoded.message);
  }
  void on_vehicle(const vehicle_state_t& message);
  void on_status(const status_t& message);
  void on_score(const score_t& message);
  void on_belief(const belief_t& message);
  void on_command(const command_t& message);
  void on_plan(const plan_t& message);
  void on_mavlink_status(const mavlink_status_t& message);
  void on_vehicle_bytes(const lcm::ReceiveBuffer* buffer, const std::string&);

  lcm::LCM bus_;
  std::atomic<bool> stop_{false};
  mutable std::mutex mutex_;
  std::vector<TimedVehicle> vehicles_;
  std::vector<TimedStatus> statuses_;
  std::optional<score_t> score_;
  std::optional<TimedBelief> belief_;
  std::optional<double> last_command_s_;
  std::vector<TimedPlan> plans_;
  std::optional<mavlink_status_t> mavlink_status_;
  std::optional<std::vector<std::uint8_t>> vehicle_bytes_;
  std::mutex publish_mutex_;
  bus::SenderClock sender_clock_;  // publish_mutex_
  std::thread thread_;
};

double wall_now_s();

// A private LCM bus on `port`: udpm on loopback's multicast group, ttl=0.
std::string url_of(int port);

// aloftd (`program`) on url_of(port), its clock `scale` times the wall's, its engines seeded with
// `seed`, its output in OUTPUT_PREFIX.out and .err; `extra`: more of its arguments, after these
// (e.g. "--set", "filter.particles=1000").
std::unique_ptr<ChildProcess> start_aloftd(const std::string& program, int port, double scale,
                                           int seed, const std::string& output_prefix,
                                           const std::vector<std::string>& extra = {});

// A bus key (bus/bus_key.hpp) of 32 bytes drawn from a fixed seed, written to `path` (replacing
// it) with mode 0600, as --bus-key and --mavlink-key want it.
bus::BusKey write_bus_key(const std::string& path, unsigned seed);

// The kernel's count, since boot and over every socket, of UDP datagrams dropped because a
// receive buffer was full (/proc/net/snmp, Udp RcvbufErrors); -1 when it cannot be read. Its rise
// over a test bounds what the test's processes lost on the bus.
std::int64_t udp_receive_buffer_drops();

// The machine's own wake-up latency, as cyclictest measures it: one thread pinned to each CPU,
// SCHED_FIFO 30 where allowed (above aloftd's estimator, 10), waking at 100 Hz on an absolute
// schedule and doing nothing else. Its worst lateness is what the machine imposes on any thread
// (a virtual machine's host can stall a vCPU for tens of milliseconds), so a timing bound on
// aloftd is only meaningful in a window where this stays within it.
class StallWatch {
 public:
  StallWatch();
  ~StallWatch();  // stops and joins
  StallWatch(const StallWatch&) = delete;
  StallWatch& operator=(const StallWatch&) = delete;

  // The worst lateness (ms) of any wake so far, over all CPUs.
  double max_late_ms() const;

 private:
  void watch(unsigned cpu);

  std::atomic<bool> stop_{false};
  std::atomic<double> max_late_ms_{0.0};
  std::vector<std::thread> threads_;
};

}  // namespace aloft::hil
