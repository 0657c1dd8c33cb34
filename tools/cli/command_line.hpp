// What aloft's programs share on their command lines (CLI11): checks for numeric options that also
// refuse NaN and infinities (CLI11's own Range, PositiveNumber and NonNegativeNumber compare with
// < and <=, which a NaN passes, so "--rate nan" used to run), and the parse that turns a usage
// error into exit status 2, as any other bad input; and --version, the same for every program.
// Header-only and stateless, but for the version's text (version.hpp, in target aloft_version,
// which aloft_cli links).
#pragma once

#include "version.hpp"

#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace aloft::cli {

namespace detail {

// A check of a finite number: `why_not(value)` says what is wrong with it, or nothing.
inline CLI::Validator finite_number(std::function<std::string(double)> why_not,
                                    const std::string& description) {
  return CLI::Validator(
      [why_not = std::move(why_not)](std::string& text) -> std::string {
        double value = 0.0;
        if (!CLI::detail::lexical_cast(text, value)) return "'" + text + "' is not a number";
        if (!std::isfinite(value)) return "'" + text + "' is not a finite number";
        const std::string why = why_not(value);
        return why.empty() ? "" : "'" + text + "' " + why;
      },
      description);
}

inline std::string format(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", value);
  return text;
}

}  // namespace detail

// A finite number in [min, max].
inline CLI::Validator finite_in(double min, double max) {
  const std::string range = "[" + detail::format(min) + ", " + detail::format(max) + "]";
  return detail::finite_number(
      [min, max, range](double v) { return v >= min && v <= max ? "" : "is not in " + range; },
      "in " + range);
}

// A finite number > 0.
inline CLI::Validator finite_positive() {
  return detail::finite_number([](double v) { return v > 0.0 ? "" : "is not > 0"; }, "> 0");
}

// A finite number ≥ 0.
inline CLI::Validator finite_non_negative() {
  return detail::finite_number([](double v) { return v >= 0.0 ? "" : "is < 0"; }, ">= 0");
}

// What `PROGRAM --version` prints: "aloftd 0.1.0 (git 1fe1d13)" (the commit when built from a
// checkout; cmake/AloftVersion.cmake).
inline std::string version_line(const std::string& program) {
  return program + " " + version_string();
}

// Adds --version to `app`: prints version_line(program) on stdout, and parse() returns 0.
inline void add_version_flag(CLI::App& app, const std::string& program) {
  app.set_version_flag("--version", version_line(program), "Print the version and exit");
}

// The exit status of bad input, a usage error included.
inline constexpr int kExitBadInput = 2;

// LCM's built-in URL, which the programs' --lcm-url help names.
inline constexpr const char* kBuiltInLcmUrl = "udpm://239.255.76.67:7667?ttl=0";

// The URL LCM itself would use: $LCM_DEFAULT_URL when set and not empty, else kBuiltInLcmUrl.
inline std::string default_lcm_url() {
  const char* url = std::getenv("LCM_DEFAULT_URL");
  return url != nullptr && *url != '\0' ? url : kBuiltInLcmUrl;
}

// --config FILE and --set KEY=VALUE, as the programs with a configuration of keys take them
// (aloftd's config/config.hpp, aloft-mavlink's bridge_config.hpp): `defaults_file` documents the
// built-in defaults, `example_keys` are a few keys for --set's help ("n_obs, planner_deadline_s").
inline void add_config_options(CLI::App& app, std::string& config_file,
                               std::vector<std::string>& sets, const std::string& defaults_file,
                               const std::string& example_keys) {
  app.add_option("--config", config_file,
                 "Configuration file (YAML, every key optional; default: the built-in defaults, "
                 "which " +
                     defaults_file + " documents)")
      ->type_name("FILE");
  app.add_option("--set", sets,
                 "Override one config key, after --config (repeatable; full key or its tail: " +
                     example_keys + ", ...)")
      ->type_name("KEY=VALUE");
}

// The configuration add_config_options asks for: `Config{}`, the file read over it when there is
// one, then the overrides. Each problem is printed to `err` on a line of its own (its
// to_string()); nothing when there was any: the caller exits kExitBadInput. `load_file(path)` and
// `apply_overrides(config, sets)` return a result with `config` (set when all is well) and
// `errors`.
template <typename Config, typename LoadFile, typename ApplyOverrides>
std::optional<Config> read_config_options(const std::string& config_file,
                                          const std::vector<std::string>& sets, LoadFile load_file,
                                          ApplyOverrides apply_overrides, std::ostream& err) {
  Config config;
  if (!config_file.empty()) {
    const auto loaded = load_file(config_file);
    for (const auto& error : loaded.errors) err << error.to_string() << '\n';
    if (!loaded.config) return std::nullopt;
    config = *loaded.config;
  }
  const auto overridden = apply_overrides(config, sets);
  for (const auto& error : overridden.errors) err << error.to_string() << '\n';
  return overridden.config;
}

// --log-level, into `log_level` (spdlog's names; log_level's value is the default).
inline void add_log_level_option(CLI::App& app, std::string& log_level) {
  app.add_option("--log-level", log_level, "trace, debug, info, warn, error, critical or off")
      ->check(CLI::IsMember({"trace", "debug", "info", "warn", "error", "critical", "off"}));
}

// Parses the command line. On --help or --version (printed) it returns 0, on a usage error (printed
// with a hint) kExitBadInput: the status to exit with. Nothing when the program should go on.
inline std::optional<int> parse(CLI::App& app, int argc, char** argv) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    return app.exit(error) == 0 ? 0 : kExitBadInput;
  }
  return std::nullopt;
}

}  // namespace aloft::cli
