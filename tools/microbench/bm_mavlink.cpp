// MAVLink 2 (mavlink/frame.hpp): what aloft-mavlink does per message. Writing one
// SET_POSITION_TARGET_LOCAL_NED (its 20 Hz stream) and parsing a second of aloft-sim's telemetry
// (20 LOCAL_POSITION_NED and 20 ATTITUDE, a HEARTBEAT), unsigned and signed (Arg 1: SHA-256 per
// frame on both sides). The stream's timestamps are made up: the replay rule only asks that they
// grow.
#include "frame.hpp"

#include <benchmark/benchmark.h>

#include <numeric>
#include <optional>
#include <vector>

namespace aloft::bench {
namespace {

std::optional<mavlink::SigningIdentity> signing_of(bool signed_frames) {
  if (!signed_frames) return std::nullopt;
  std::array<std::uint8_t, bus::kKeySize_bytes> key_bytes{};
  std::iota(key_bytes.begin(), key_bytes.end(), std::uint8_t{3});
  return mavlink::SigningIdentity{bus::BusKey(key_bytes), 1};
}

void BM_MavlinkWriteSetpoint(benchmark::State& state) {
  mavlink::FrameWriter writer(1, 191, signing_of(state.range(0) == 1));
  mavlink::SetPositionTargetLocalNed setpoint;
  setpoint.x = 12.5F;
  setpoint.y = -40.25F;
  setpoint.z = -20.0F;
  setpoint.yaw = 1.0F;
  setpoint.type_mask = mavlink::kPositionAndYaw;
  setpoint.target_system = 1;
  setpoint.target_component = 1;
  std::uint64_t timestamp = 1'000'000;
  for (auto _ : state) {
    setpoint.time_boot_ms += 50;
    std::vector<std::uint8_t> frame = writer.write(setpoint, ++timestamp);
    benchmark::DoNotOptimize(frame);
  }
}
BENCHMARK(BM_MavlinkWriteSetpoint)->Arg(0)->Arg(1);

void BM_MavlinkParseTelemetrySecond(benchmark::State& state) {
  const bool signed_frames = state.range(0) == 1;
  mavlink::FrameWriter writer(1, 1, signing_of(signed_frames));
  std::vector<std::uint8_t> second;
  std::uint64_t timestamp = 1'000'000;
  const auto append = [&](const mavlink::Message& message) {
    const std::vector<std::uint8_t> frame = writer.write(message, ++timestamp);
    second.insert(second.end(), frame.begin(), frame.end());
  };
  append(mavlink::Heartbeat{});
  for (std::uint32_t step = 0; step < 20; ++step) {
    mavlink::LocalPositionNed position;
    position.time_boot_ms = 50 * step;
    position.x = 0.4F * static_cast<float>(step);
    position.vx = 8.0F;
    append(position);
    mavlink::Attitude attitude;
    attitude.time_boot_ms = 50 * step;
    attitude.yaw = 0.1F * static_cast<float>(step);
    append(attitude);
  }
  std::optional<mavlink::FrameParser> parser;
  long frames = 0;
  for (auto _ : state) {
    state.PauseTiming();
    // A fresh parser each time: with a key, the same frames again would be replays.
    if (signed_frames) {
      std::array<std::uint8_t, bus::kKeySize_bytes> key_bytes{};
      std::iota(key_bytes.begin(), key_bytes.end(), std::uint8_t{3});
      parser.emplace(bus::BusKey(key_bytes));
    } else {
      parser.emplace();
    }
    state.ResumeTiming();
    parser->feed(second, timestamp, [&](const mavlink::ReceivedFrame&) { ++frames; });
  }
  if (frames != 41 * static_cast<long>(state.iterations())) state.SkipWithError("frames lost");
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * second.size()));
}
BENCHMARK(BM_MavlinkParseTelemetrySecond)->Arg(0)->Arg(1);

}  // namespace
}  // namespace aloft::bench
