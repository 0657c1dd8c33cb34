// A race on purpose, in an LCM handler, for ctest tsan_sees_a_race_in_an_lcm_handler: the handler
// (called by LCM's dispatch on the io thread, as aloftd's handlers are) writes a counter that the
// main thread reads without a lock. ThreadSanitizer must report it with tests/tsan.supp in force;
// a suppression naming liblcm or LCM's dispatch (race:liblcm.so.1 did) would hide it, and with
// it every race in aloft's own handlers. Built only with ALOFT_SANITIZE_THREAD.
#include <lcm/lcm-cpp.hpp>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <string>
#include <thread>

namespace {

long handled = 0;  // the racy counter: written by the handler, read by main, no lock

struct Counter {
  void on_message(const lcm::ReceiveBuffer*, const std::string&) { ++handled; }
};

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s LCM_URL\n", argv[0]);
    return 2;
  }
  lcm::LCM bus(argv[1]);
  if (!bus.good()) {
    std::fprintf(stderr, "lcm_handler_race: LCM did not start on %s\n", argv[1]);
    return 1;
  }
  Counter counter;
  bus.subscribe("TSAN_RACE", &Counter::on_message, &counter);
  std::atomic<bool> stop{false};
  std::thread io([&] {
    while (!stop) bus.handleTimeout(20);
  });
  long seen = 0;
  const char byte = 1;
  for (int i = 0; i < 50; ++i) {
    bus.publish("TSAN_RACE", &byte, 1);
    seen += handled;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  stop = true;
  io.join();
  std::printf("handled %ld, seen %ld\n", handled, seen);
  return handled > 0 ? 0 : 1;  // no message handled: nothing raced, the test says nothing
}
