#include "bridge/message_budget.hpp"

#include <cstdint>

namespace aloft::bridge {
namespace {

// Reads an encoded mission_t front to back in the order of lcmtypes/mission_t.lcm (nested
// structs without their fingerprints, as lcm-gen encodes them). Tests compare its walk with
// getEncodedSize(), so a field added to the schema and not here fails them.
class MissionWalk {
 public:
  MissionWalk(const void* data, std::size_t size)
      : data_(static_cast<const std::uint8_t*>(data)), size_(size) {}

  // False once the message ended early; `problem` says so.
  bool skip(std::size_t bytes) {
    if (!problem.empty()) return false;
    if (bytes > size_ - pos_) {
      problem = "ends early (" + std::to_string(size_) + " bytes)";
      return false;
    }
    pos_ += bytes;
    return true;
  }

  // A count in [0, limit]; -1 after a problem.
  std::int64_t count(const std::string& path, std::int64_t limit) {
    std::int64_t n = int32();
    if (n < 0) return -1;
    if (n > limit) {
      problem = path + ": count " + std::to_string(n) + " outside 0.." + std::to_string(limit);
      over_limit = true;
      return -1;
    }
    return n;
  }

  bool string(const std::string& path) {
    const std::int64_t length = int32();  // characters and the terminating NUL
    if (length < 0) return false;
    if (length < 1 || static_cast<std::size_t>(length) > kMaxNameLength + 1) {
      problem = path + ": a string of " + std::to_string(length) + " bytes";
      over_limit = length > 1;
      return false;
    }
    return skip(static_cast<std::size_t>(length));
  }

  bool at_end() {
    if (problem.empty() && pos_ != size_)
      problem = "runs on past its content (" + std::to_string(size_ - pos_) + " bytes more)";
    return problem.empty();
  }

  std::string problem;
  bool over_limit = false;

 private:
  std::int64_t int32() {
    if (!skip(wire::kInt32)) return -1;
    const std::uint8_t* p = data_ + pos_ - wire::kInt32;
    const std::uint32_t raw = (std::uint32_t{p[0]} << 24) | (std::uint32_t{p[1]} << 16) |
                              (std::uint32_t{p[2]} << 8) | std::uint32_t{p[3]};
    const auto value = static_cast<std::int32_t>(raw);
    if (value < 0) {
      problem = "a negative count or length (" + std::to_string(value) + ")";
      return -1;
    }
    return value;
  }

  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
};

std::string indexed(const char* base, std::int64_t index) {
  return std::string(base) + "[" + std::to_string(index) + "]";
}

std::string mission_count_problem(MissionWalk& walk) {
  if (!walk.skip(wire::kFingerprint + wire::kInt64 + wire::kInt32) || !walk.string("name") ||
      !walk.skip((1 + 4 + 5 + 1 + 6) * wire::kDouble)) {
    return walk.problem;
  }
  const std::int64_t obstacles = walk.count("obstacles", kMaxObstacles);
  std::int64_t vertices_in_all = 0;
  for (std::int64_t i = 0; i < obstacles; ++i) {
    const std::int64_t n = walk.count(indexed("obstacles", i) + ".polygon", kMaxPolygonVertices);
    if (n < 0) return walk.problem;
    vertices_in_all += n;
    if (vertices_in_all > kMaxVertices) {
      walk.over_limit = true;
      return "obstacles: more than " + std::to_string(kMaxVertices) + " vertices in all";
    }
    if (!walk.skip(static_cast<std::size_t>(n) * 2 * wire::kDouble + 2 * wire::kByte))
      return walk.problem;
  }
  if (obstacles < 0) return walk.problem;
  const std::int64_t areas = walk.count("finish_areas", kMaxFinishAreas);
  if (areas < 0 || !walk.skip(static_cast<std::size_t>(areas) * 5 * wire::kDouble))
    return walk.problem;
  const std::int64_t nodes = walk.count("roads.nodes", kMaxRoadNodes);
  if (nodes < 0) return walk.problem;
  for (std::int64_t i = 0; i < nodes; ++i) {
    if (!walk.string(indexed("roads.nodes", i))) return walk.problem;
  }
  if (!walk.skip(static_cast<std::size_t>(nodes) * 2 * wire::kDouble)) return walk.problem;
  const std::int64_t links = walk.count("roads.links", kMaxRoadLinks);
  if (links < 0 || !walk.skip(static_cast<std::size_t>(links) * 2 * wire::kInt32))
    return walk.problem;
  const std::int64_t agents = walk.count("agents", kMaxAgents);
  if (agents < 0) return walk.problem;
  for (std::int64_t i = 0; i < agents; ++i) {
    if (!walk.string(indexed("agents", i) + ".id") ||
        !walk.skip(2 * wire::kByte + 10 * wire::kDouble)) {
      return walk.problem;
    }
  }
  walk.at_end();
  return walk.problem;
}

}  // namespace

std::string over_budget(std::size_t size_bytes, std::size_t budget_bytes) {
  if (size_bytes <= budget_bytes) return "";
  return std::to_string(size_bytes) + " bytes, over its budget of " + std::to_string(budget_bytes) +
         " bytes";
}

CountCheck check_mission_counts(const void* data, std::size_t size_bytes) {
  if (data == nullptr) return {"no data", false};
  MissionWalk walk(data, size_bytes);
  std::string problem = mission_count_problem(walk);
  return {problem, walk.over_limit};
}

}  // namespace aloft::bridge
