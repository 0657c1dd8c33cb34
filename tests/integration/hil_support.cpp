#include "hil_support.hpp"

#include <fcntl.h>
#include <pthread.h>
#include <sched.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>
#include <algorithm>
#include <array>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <random>
#include <sstream>
#include <stdexcept>

namespace aloft::hil {

double wall_now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

std::string url_of(int port) { return "udpm://239.255.76.67:" + std::to_string(port) + "?ttl=0"; }

std::unique_ptr<ChildProcess> start_aloftd(const std::string& program, int port, double scale,
                                           int seed, const std::string& output_prefix,
                                           const std::vector<std::string>& extra) {
  std::vector<std::string> argv{
      program,  "--lcm-url",         url_of(port), "--time-scale", std::to_string(scale),
      "--seed", std::to_string(seed)};
  argv.insert(argv.end(), extra.begin(), extra.end());
  return std::make_unique<ChildProcess>(argv, output_prefix);
}

bus::BusKey write_bus_key(const std::string& path, unsigned seed) {
  std::mt19937 engine(seed);
  std::array<std::uint8_t, bus::kKeySize_bytes> bytes{};
  for (std::uint8_t& byte : bytes) byte = static_cast<std::uint8_t>(engine());
  std::remove(path.c_str());
  const int fd = open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0600);
  if (fd < 0) throw std::runtime_error("write_bus_key: cannot create " + path);
  const bool written = write(fd, bytes.data(), bytes.size()) == static_cast<ssize_t>(bytes.size());
  close(fd);
  if (!written) throw std::runtime_error("write_bus_key: cannot write " + path);
  return bus::BusKey(bytes);
}

std::int64_t udp_receive_buffer_drops() {
  std::ifstream snmp("/proc/net/snmp");
  std::string header, values;
  for (std::string line; std::getline(snmp, line);) {
    if (line.rfind("Udp: ", 0) != 0) continue;
    if (header.empty())
      header = line;
    else
      values = line;
  }
  std::istringstream names(header), numbers(values);
  std::string name, number;
  while (names >> name && numbers >> number) {
    if (name == "RcvbufErrors") return std::stoll(number);
  }
  return -1;
}

ChildProcess::ChildProcess(const std::vector<std::string>& argv, const std::string& output_prefix)
    : out_file_(output_prefix + ".out"), err_file_(output_prefix + ".err") {
  // Emptied here, before the fork: were the child to do it, the parent could read a previous
  // run's output in between (a test waiting for a line would find the old one).
  for (const std::string& file : {out_file_, err_file_}) {
    const int fd = open(file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) close(fd);
  }
  pid_ = fork();
  if (pid_ < 0) throw std::runtime_error("fork failed");
  if (pid_ == 0) {
    const int out = open(out_file_.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
    const int err = open(err_file_.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
    if (out >= 0) dup2(out, STDOUT_FILENO);
    if (err >= 0) dup2(err, STDERR_FILENO);
    std::vector<char*> args;
    for (const std::string& arg : argv) args.push_back(const_cast<char*>(arg.c_str()));
    args.push_back(nullptr);
    execv(args[0], args.data());
    _exit(127);
  }
}

ChildProcess::~ChildProcess() {
  if (!status_) {
    send(SIGKILL);
    wait(10.0);
  }
}

void ChildProcess::send(int signal) {
  if (pid_ > 0 && !status_) kill(pid_, signal);
}

std::optional<int> ChildProcess::wait(double timeout_s) {
  const double until = wall_now_s() + timeout_s;
  while (!status_) {
    int raw = 0;
    const pid_t done = waitpid(pid_, &raw, WNOHANG);
    if (done == pid_) {
      status_ = WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
      break;
    }
    if (wall_now_s() >= until) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return status_;
}

namespace {
std::string read_all(const std::string& file) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}
}  // namespace

std::string ChildProcess::stdout_text() const { return read_all(out_file_); }
std::string ChildProcess::stderr_text() const { return read_all(err_file_); }

BusProbe::BusProbe(const std::string& url) : bus_(url) {
  if (!bus_.good()) throw std::runtime_error("BusProbe: LCM did not start on " + url);
  bus_.subscribeFunction("ALOFT_VEHICLE_STATE",
                         &BusProbe::on_decoded<vehicle_state_t, &BusProbe::on_vehicle>, this);
  bus_.subscribeFunction("ALOFT_STATUS", &BusProbe::on_decoded<status_t, &BusProbe::on_status>,
                         this);
  bus_.subscribeFunction("ALOFT_SCORE", &BusProbe::on_decoded<score_t, &BusProbe::on_score>, this);
  bus_.subscribeFunction("ALOFT_BELIEF", &BusProbe::on_decoded<belief_t, &BusProbe::on_belief>,
                         this);
  bus_.subscribeFunction("ALOFT_COMMAND", &BusProbe::on_decoded<command_t, &BusProbe::on_command>,
                         this);
  bus_.subscribeFunction("ALOFT_PLAN", &BusProbe::on_decoded<plan_t, &BusProbe::on_plan>, this);
  bus_.subscribeFunction("ALOFT_MAVLINK_STATUS",
                         &BusProbe::on_decoded<mavlink_status_t, &BusProbe::on_mavlink_status>,
                         this);
  bus_.subscribe("ALOFT_VEHICLE_STATE", &BusProbe::on_vehicle_bytes, this);
  thread_ = std::thread([this] {
    while (!stop_.load()) bus_.handleTimeout(20);
  });
}

BusProbe::~BusProbe() {
  stop_.store(true);
  thread_.join();
}

void BusProbe::on_vehicle(const vehicle_state_t& message) {
  const std::lock_guard lock(mutex_);
  vehicles_.push_back({{wall_now_s()}, message});
}
void BusProbe::on_status(const status_t& message) {
  const std::lock_guard lock(mutex_);
  statuses_.push_back({{wall_now_s()}, message});
}
void BusProbe::on_score(const score_t& message) {
  const std::lock_guard lock(mutex_);
  score_ = message;
}
void BusProbe::on_belief(const belief_t& message) {
  const std::lock_guard lock(mutex_);
  belief_ = TimedBelief{{wall_now_s()}, message};
}
void BusProbe::on_command(const command_t&) {
  const std::lock_guard lock(mutex_);
  last_command_s_ = wall_now_s();
}

void BusProbe::on_plan(const plan_t& message) {
  TimedPlan plan;
  plan.wall_s = wall_now_s();
  plan.sequence = message.sequence;
  plan.plan_time_ms = message.plan_time_ms;
  plan.deadline_ms = message.deadline_ms;
  plan.depth_reached = message.depth_reached;
  plan.n_points = message.n_points;
  plan.growth_stop = message.growth_stop;
  const std::lock_guard lock(mutex_);
  plans_.push_back(plan);
}

void BusProbe::on_mavlink_status(const mavlink_status_t& message) {
  const std::lock_guard lock(mutex_);
  mavlink_status_ = message;
}

std::vector<TimedVehicle> BusProbe::vehicles() const {
  const std::lock_guard lock(mutex_);
  return vehicles_;
}
std::vector<TimedStatus> BusProbe::statuses() const {
  const std::lock_guard lock(mutex_);
  return statuses_;
}
std::optional<score_t> BusProbe::last_score() const {
  const std::lock_guard lock(mutex_);
  return score_;
}
std::optional<TimedBelief> BusProbe::last_belief() const {
  const std::lock_guard lock(mutex_);
  return belief_;
}
std::optional<double> BusProbe::last_command_wall_s() const {
  const std::lock_guard lock(mutex_);
  return last_command_s_;
}

std::optional<mavlink_status_t> BusProbe::last_mavlink_status() const {
  const std::lock_guard lock(mutex_);
  return mavlink_status_;
}

void BusProbe::on_vehicle_bytes(const lcm::ReceiveBuffer* buffer, const std::string&) {
  const auto* data = static_cast<const std::uint8_t*>(buffer->data);
  const std::lock_guard lock(mutex_);
  vehicle_bytes_.emplace(data, data + buffer->data_size);
}

std::optional<std::vector<std::uint8_t>> BusProbe::last_vehicle_bytes() const {
  const std::lock_guard lock(mutex_);
  return vehicle_bytes_;
}

std::vector<TimedPlan> BusProbe::plans() const {
  const std::lock_guard lock(mutex_);
  return plans_;
}

void BusProbe::publish_raw(const std::string& channel, const std::vector<std::uint8_t>& bytes) {
  const std::lock_guard lock(publish_mutex_);
  bus_.publish(channel, bytes.data(), static_cast<unsigned int>(bytes.size()));
}

void BusProbe::publish_signed(const std::string& channel, const std::vector<std::uint8_t>& bytes,
                              const bus::BusKey& key, std::uint8_t link_id) {
  const std::lock_guard lock(publish_mutex_);
  std::vector<std::uint8_t> message = bytes;
  const bus::SignatureFields fields{link_id, sender_clock_.next(bus::system_signature_timestamp())};
  bus::append_signature(message, channel, key, fields);
  bus_.publish(channel, message.data(), static_cast<unsigned int>(message.size()));
}

bool BusProbe::wait_for(const std::function<bool()>& condition, double timeout_s) {
  const double until = wall_now_s() + timeout_s;
  while (wall_now_s() < until) {
    if (condition()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return condition();
}

StallWatch::StallWatch() {
  const unsigned cpus = std::max(1u, std::thread::hardware_concurrency());
  for (unsigned cpu = 0; cpu < cpus; ++cpu) threads_.emplace_back([this, cpu] { watch(cpu); });
}

StallWatch::~StallWatch() {
  stop_.store(true);
  for (std::thread& thread : threads_) thread.join();
}

double StallWatch::max_late_ms() const { return max_late_ms_.load(); }

void StallWatch::watch(unsigned cpu) {
  cpu_set_t set;
  CPU_ZERO(&set);
  CPU_SET(cpu, &set);
  pthread_setaffinity_np(pthread_self(), sizeof set, &set);  // best effort, as the priority
  sched_param priority{};
  priority.sched_priority = 30;
  pthread_setschedparam(pthread_self(), SCHED_FIFO, &priority);
  constexpr long kPeriod_ns = 10'000'000;  // 100 Hz
  timespec at{};
  clock_gettime(CLOCK_MONOTONIC, &at);
  while (!stop_.load()) {
    at.tv_nsec += kPeriod_ns;
    if (at.tv_nsec >= 1'000'000'000L) {
      at.tv_nsec -= 1'000'000'000L;
      ++at.tv_sec;
    }
    clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &at, nullptr);
    timespec now{};
    clock_gettime(CLOCK_MONOTONIC, &now);
    const double late_ms = static_cast<double>(now.tv_sec - at.tv_sec) * 1e3 +
                           static_cast<double>(now.tv_nsec - at.tv_nsec) * 1e-6;
    double seen = max_late_ms_.load();
    while (late_ms > seen && !max_late_ms_.compare_exchange_weak(seen, late_ms)) {
    }
  }
}

}  // namespace aloft::hil
