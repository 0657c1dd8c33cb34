// What the fuzz targets in targets/ share: the fixed mission that decoders are checked against
// (the shipped crossroads scenario: roads, road and free agents, a target, obstacles and finish
// areas, so every check after a decoder runs), LCM decoding as aloftd and aloft-view do it (the
// one codec, bus/lcm_codec.hpp: the message must use every byte), and the way a target reports a
// broken property (abort, which libFuzzer and the replay driver both report as a failure).
// Single-threaded, like libFuzzer.
#pragma once

#include "aloft/world/scenario.hpp"
#include "aloft/world/scenario_loader.hpp"

#include "lcm_codec.hpp"

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <utility>
#include <vector>

namespace aloft::fuzz {

[[noreturn]] inline void broken(const std::string& property) {
  std::fprintf(stderr, "fuzz property broken: %s\n", property.c_str());
  std::abort();
}

inline void require(bool holds, const std::string& property) {
  if (!holds) broken(property);
}

// Loaded on first use from the source tree (ALOFT_SOURCE_DIR, a compile definition).
inline const Scenario& crossroads() {
  static const Scenario scenario = [] {
    const std::string path = std::string(ALOFT_SOURCE_DIR) + "/config/scenarios/crossroads.yaml";
    ScenarioLoadResult loaded = load_scenario_file(path);
    if (!loaded.scenario) broken("the fixed mission " + path + " loads");
    return std::move(*loaded.scenario);
  }();
  return scenario;
}

inline const Mission& mission() { return crossroads().mission; }

// True when `data` is exactly one encoding of Message, then in `message`.
template <typename Message>
bool decode_all(Message& message, const std::uint8_t* data, std::size_t size) {
  bus::DecodeResult<Message> decoded = bus::decode<Message>(data, size);
  if (!decoded) return false;
  message = std::move(*decoded.message);
  return true;
}

template <typename Message>
std::vector<std::uint8_t> encoded(const Message& message) {
  try {
    return bus::encode(message);
  } catch (const bus::EncodeError& error) {
    broken(std::string("an encoding fills its size: ") + error.what());
  }
}

// What a decoder's encoder made of its own output must decode again.
template <typename Message>
Message over_the_wire(const Message& message) {
  const std::vector<std::uint8_t> bytes = encoded(message);
  Message back;
  require(decode_all(back, bytes.data(), bytes.size()), "an encoding decodes");
  return back;
}

// Splits a target's input into messages for the stateful targets: each is one byte (the channel's
// index, modulo the channel count), two bytes of length (little-endian, cut to what is left) and
// that many bytes. make_corpus.cpp writes the same framing.
struct Framed {
  std::size_t channel = 0;
  const std::uint8_t* data = nullptr;
  std::size_t size = 0;
};

inline std::vector<Framed> split_frames(const std::uint8_t* data, std::size_t size,
                                        std::size_t channels) {
  std::vector<Framed> frames;
  std::size_t at = 0;
  while (at + 3 <= size) {
    Framed f;
    f.channel = data[at] % channels;
    std::size_t length = data[at + 1] | (static_cast<std::size_t>(data[at + 2]) << 8);
    at += 3;
    if (length > size - at) length = size - at;
    f.data = data + at;
    f.size = length;
    at += length;
    frames.push_back(f);
  }
  return frames;
}

}  // namespace aloft::fuzz
