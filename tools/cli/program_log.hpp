// The log of a long-running aloft program (aloftd, aloft-mavlink, aloft-view): spdlog on stderr,
// in colour on a terminal, one pattern for all of them. Header-only over spdlog (what includes it
// links spdlog::spdlog); main's thread, once.
#pragma once

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <memory>
#include <string>

namespace aloft::cli {

// The logger `name` (the program's), at `level` (a --log-level name: cli::add_log_level_option).
inline std::shared_ptr<spdlog::logger> stderr_logger(const std::string& name,
                                                     const std::string& level) {
  auto log = spdlog::stderr_color_mt(name);
  log->set_level(spdlog::level::from_str(level));
  log->set_pattern("%Y-%m-%d %H:%M:%S.%e %^%l%$ %v");
  return log;
}

}  // namespace aloft::cli
