// Signed LCM (bus/signature.hpp): signing one message and verifying it, as a publisher and a
// receiver do for every message, for a typical message (1 KiB: a command, a vehicle state, a
// frame of detections) and a large one (100 KiB: a mission or a belief). Bytes from a fixed seed.
#include "signature.hpp"

#include <benchmark/benchmark.h>

#include <numeric>
#include <random>
#include <vector>

namespace aloft::bench {
namespace {

void BM_BusSignAndVerify(benchmark::State& state) {
  std::array<std::uint8_t, bus::kKeySize_bytes> key_bytes{};
  std::iota(key_bytes.begin(), key_bytes.end(), std::uint8_t{7});
  const bus::BusKey key(key_bytes);
  std::mt19937 engine(15);
  std::vector<std::uint8_t> payload(static_cast<std::size_t>(state.range(0)));
  for (std::uint8_t& byte : payload) byte = static_cast<std::uint8_t>(engine());
  std::vector<std::uint8_t> message;
  std::uint64_t timestamp = 1;
  for (auto _ : state) {
    message = payload;
    bus::append_signature(message, "ALOFT_VEHICLE_STATE", key, {1, ++timestamp});
    const bus::Verified verified = bus::verify(message, "ALOFT_VEHICLE_STATE", key);
    benchmark::DoNotOptimize(verified);
    if (verified.check != bus::Check::valid) state.SkipWithError("did not verify");
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations()) * state.range(0));
}
BENCHMARK(BM_BusSignAndVerify)->Arg(1024)->Arg(100 * 1024);

}  // namespace
}  // namespace aloft::bench
