// aloft-view: the operator's live map. Listens to the ALOFT_* channels of an LCM bus (or replays
// an lcm-logger file) and serves one page that draws what the daemon believes and intends, plus
// GET /state and GET /events for scripts (tools/view/README.md). Threads: main (HTTP server,
// cpp-httplib's pool answering requests), one bus or replay thread feeding the Hub, and a watcher
// that turns SIGINT/SIGTERM or --max-runtime into a clean stop.
#include "hub.hpp"
#include "log_replay.hpp"

#include "aloft/config/config.hpp"

#include "bus_options.hpp"
#include "command_line.hpp"
#include "program_log.hpp"
#include "signed_bus.hpp"

#include <httplib.h>
#include <spdlog/spdlog.h>
#include <unistd.h>
#include <CLI/CLI.hpp>
#include <lcm/lcm-cpp.hpp>

#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <limits>
#include <optional>
#include <string>
#include <thread>

#ifndef ALOFT_VIEW_SOURCE_WEB
#define ALOFT_VIEW_SOURCE_WEB ""
#endif
#ifndef ALOFT_VIEW_INSTALL_WEB
#define ALOFT_VIEW_INSTALL_WEB ""
#endif

namespace {

namespace fs = std::filesystem;
using aloft::view::Hub;

// At most this many updates a second to each /events client: the page redraws at its own pace and
// a replay at 50x would otherwise send hundreds.
constexpr auto kUpdatePeriod = std::chrono::milliseconds(100);
// An /events client hears at least this often (a comment line when nothing changed), which is
// also how soon a vanished one is noticed.
constexpr auto kKeepAlive = std::chrono::milliseconds(1000);
constexpr auto kReplayTick = std::chrono::milliseconds(20);
// Enough threads for several browsers and scripts at once: each /events client holds one.
constexpr std::size_t kHttpThreads = 16;

std::atomic<bool> g_signalled{false};
extern "C" void on_signal(int) { g_signalled.store(true); }

std::int64_t wall_utime() {
  return std::chrono::duration_cast<std::chrono::microseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

struct Address {
  std::string host;
  int port = 0;
};

// ADDR:PORT (IPv4 address or host name; PORT 0-65535, 0: any free port).
std::optional<Address> parse_address(const std::string& text) {
  const std::size_t colon = text.rfind(':');
  if (colon == std::string::npos || colon == 0 || colon + 1 == text.size()) return std::nullopt;
  const std::string port = text.substr(colon + 1);
  if (port.find_first_not_of("0123456789") != std::string::npos || port.size() > 5) {
    return std::nullopt;
  }
  const int number = std::stoi(port);
  if (number > 65535) return std::nullopt;
  return Address{text.substr(0, colon), number};
}

// The page's folder: --web-root, else the installed one beside the binary, else the
// configured install path, else the source tree's (a build that was not installed).
std::optional<fs::path> find_web_root(const std::string& given) {
  const auto has_page = [](const fs::path& dir) {
    std::error_code error;
    return fs::is_regular_file(dir / "index.html", error);
  };
  if (!given.empty()) return has_page(given) ? std::optional<fs::path>(given) : std::nullopt;
  std::error_code error;
  const fs::path exe = fs::read_symlink("/proc/self/exe", error);
  std::vector<fs::path> candidates;
  if (!error) candidates.push_back(exe.parent_path().parent_path() / "share/aloft/view");
  candidates.emplace_back(ALOFT_VIEW_INSTALL_WEB);
  candidates.emplace_back(ALOFT_VIEW_SOURCE_WEB);
  for (const fs::path& dir : candidates) {
    if (!dir.empty() && has_page(dir)) return dir;
  }
  return std::nullopt;
}

// Hands every message of the Hub's channels that the bus lets through (signature.hpp: with a key
// what is validly signed and fresh; the trailer cut off) to it, stamped with the wall clock.
// Subscribes before the address is announced, so that nothing sent once the line is out is lost.
void subscribe(aloft::bus::SignedBus& bus, Hub& hub) {
  for (const std::string& channel : hub.channel_names()) {
    bus.subscribe(channel, [&hub](const std::string& name, const std::uint8_t* data,
                                  std::size_t size) { hub.feed(name, data, size, wall_utime()); });
  }
}

// How often at most the bus's drops are logged.
constexpr auto kDropLogPeriod = std::chrono::seconds(10);

// Feeds the Hub from the bus until `stop`, logging what the bus dropped now and then.
void listen(lcm::LCM& lcm, const aloft::bus::SignedBus& bus, const std::atomic<bool>& stop,
            spdlog::logger& log) {
  aloft::bus::BusCounts reported;
  auto next_report = std::chrono::steady_clock::now() + kDropLogPeriod;
  while (!stop.load()) {
    lcm.handleTimeout(100);
    if (std::chrono::steady_clock::now() < next_report) continue;
    next_report += kDropLogPeriod;
    const aloft::bus::BusCounts counts = bus.counts();
    if (counts.total.dropped() > reported.total.dropped()) {
      log.warn("bus: dropped {} message(s) not validly signed or replayed: {}",
               counts.total.dropped() - reported.total.dropped(),
               aloft::bus::describe_drops(reported, counts));
      reported = counts;
    }
  }
}

// Moves the replay's head at the wall clock's pace until `stop`.
void replay(Hub& hub, const std::atomic<bool>& stop) {
  auto last = std::chrono::steady_clock::now();
  while (!stop.load()) {
    std::this_thread::sleep_for(kReplayTick);
    const auto now = std::chrono::steady_clock::now();
    hub.tick_replay(std::chrono::duration<double>(now - last).count());
    last = now;
  }
}

void serve_events(Hub& hub, httplib::Response& response, std::shared_ptr<spdlog::logger> log) {
  static std::atomic<int> clients{0};
  log->info("an /events client joined ({} now)", ++clients);
  response.set_header("Cache-Control", "no-cache");
  response.set_header("X-Accel-Buffering", "no");
  struct Stream {
    std::uint64_t seen = 0;
    std::chrono::steady_clock::time_point last_sent{};
  };
  auto stream = std::make_shared<Stream>();
  response.set_chunked_content_provider(
      "text/event-stream",
      [&hub, stream](std::size_t, httplib::DataSink& sink) {
        std::this_thread::sleep_until(stream->last_sent + kUpdatePeriod);
        const std::optional<std::string> update = hub.next_update(
            stream->seen, std::chrono::duration_cast<std::chrono::milliseconds>(kKeepAlive));
        if (hub.stopped()) {
          sink.done();
          return false;
        }
        const std::string chunk = update ? "data: " + *update + "\n\n" : ": keep-alive\n\n";
        stream->last_sent = std::chrono::steady_clock::now();
        return sink.write(chunk.data(), chunk.size());
      },
      [log](bool) { log->info("an /events client left ({} now)", --clients); });
}

std::optional<double> number_parameter(const httplib::Request& request, const char* name) {
  if (!request.has_param(name)) return std::nullopt;
  const std::string text = request.get_param_value(name);
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(value)) {
    return std::nullopt;
  }
  return value;
}

// POST /control?action=play|pause|seek&position_s=S|speed&speed=X (replay only).
void serve_control(Hub& hub, const httplib::Request& request, httplib::Response& response) {
  const auto reply = [&](int status, const std::string& error) {
    response.status = status;
    if (error.empty()) {
      response.set_content(hub.state_text(), "application/json");
    } else {
      response.set_content(nlohmann::json{{"error", error}}.dump(), "application/json");
    }
  };
  if (!hub.replaying()) return reply(409, "not replaying a log: start aloft-view --log FILE");
  const std::string action = request.get_param_value("action");
  if (action == "play") return reply(200, hub.control_play() ? "" : "no replay");
  if (action == "pause") return reply(200, hub.control_pause() ? "" : "no replay");
  if (action == "seek") {
    const std::optional<double> position = number_parameter(request, "position_s");
    if (!position) return reply(400, "seek needs position_s, a finite number of seconds");
    return reply(200, hub.control_seek(*position) ? "" : "no replay");
  }
  if (action == "speed") {
    const std::optional<double> speed = number_parameter(request, "speed");
    if (!speed || !(*speed > 0.0) || *speed > 1000.0) {
      return reply(400, "speed needs speed, a number in (0, 1000]");
    }
    return reply(200, hub.control_speed(*speed) ? "" : "no replay");
  }
  reply(400, "action must be play, pause, seek or speed");
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "aloft-view: a live map of an aloft bus in the browser — the world, the vehicle and its "
      "track, the camera, each agent's particles, the current plan, the failsafe state, the score "
      "and the loop's health — and GET /state (JSON) and GET /events (Server-Sent Events) for "
      "scripts. With --log it replays an lcm-logger file instead, with play, pause and seek."};
  app.set_help_flag("-h,--help", "Print this help and exit");
  aloft::cli::add_version_flag(app, "aloft-view");
  std::string http = "127.0.0.1:8080";
  app.add_option("--http", http,
                 "Serve on ADDR:PORT (default 127.0.0.1:8080, this machine only; any other "
                 "address is your explicit choice; PORT 0 picks a free one)")
      ->type_name("ADDR:PORT");
  std::string lcm_url;
  app.add_option("--lcm-url", lcm_url,
                 "LCM URL to listen on (default: daemon.lcm_url of --config, else "
                 "$LCM_DEFAULT_URL, else " +
                     std::string(aloft::cli::kBuiltInLcmUrl) + ")")
      ->type_name("URL");
  std::string log_file;
  app.add_option("--log", log_file, "Replay this lcm-logger file instead of listening to a bus")
      ->type_name("FILE");
  std::string config_file;
  app.add_option("--config", config_file,
                 "aloftd's configuration file, for its channel names (daemon.channels) and LCM "
                 "URL (default: the built-in names, ALOFT_*)")
      ->type_name("FILE");
  std::string web_root;
  app.add_option("--web-root", web_root,
                 "Folder of the page's files (default: the installed share/aloft/view)")
      ->type_name("DIR");
  double max_runtime_s = std::numeric_limits<double>::infinity();
  app.add_option("--max-runtime", max_runtime_s,
                 "Stop after this many seconds (tests; default: until SIGINT/SIGTERM)")
      ->type_name("S")
      ->check(aloft::cli::finite_positive());
  std::string log_level = "info";
  aloft::cli::add_log_level_option(app, log_level);
  aloft::bus::BusOptions bus_options{"", aloft::bus::kLinkAloftView};
  aloft::bus::add_bus_options(app, bus_options, false);
  app.footer(
      "Exit status: 0 after SIGINT/SIGTERM (or --max-runtime), 2 bad usage, configuration, log "
      "file or page folder, 1 LCM could not start or the address could not be bound.\n"
      "Examples: aloft-view --lcm-url 'udpm://239.255.76.67:7701?ttl=0'   # then open "
      "http://127.0.0.1:8080/\n"
      "          aloft-view --log build/demo/last.lcmlog --http 127.0.0.1:8081\n"
      "          curl -s http://127.0.0.1:8080/state | python3 -m json.tool\n"
      "          curl -sN http://127.0.0.1:8080/events");
  if (const std::optional<int> status = aloft::cli::parse(app, argc, argv)) return *status;

  const auto log = aloft::cli::stderr_logger("aloft-view", log_level);

  std::optional<aloft::bus::BusKey> bus_key;
  if (!aloft::bus::load_key_option(bus_options, "aloft-view", bus_key, std::cerr)) {
    return aloft::cli::kExitBadInput;
  }
  const std::optional<Address> address = parse_address(http);
  if (!address) {
    std::cerr << "aloft-view: --http '" << http << "' is not ADDR:PORT (PORT 0-65535)\n";
    return aloft::cli::kExitBadInput;
  }
  aloft::AloftConfig config;
  if (!config_file.empty()) {
    const aloft::ConfigResult loaded = aloft::load_config_file(config_file);
    for (const aloft::ConfigError& error : loaded.errors) std::cerr << error.to_string() << '\n';
    if (!loaded.config) return aloft::cli::kExitBadInput;
    config = *loaded.config;
  }
  const std::optional<fs::path> root = find_web_root(web_root);
  if (!root) {
    std::cerr << "aloft-view: no index.html in "
              << (web_root.empty()
                      ? "the installed page folder (share/aloft/view) or " ALOFT_VIEW_SOURCE_WEB
                      : "'" + web_root + "'")
              << "; give the page's folder with --web-root\n";
    return aloft::cli::kExitBadInput;
  }

  Hub hub(config.daemon.channels, wall_utime);
  std::optional<lcm::LCM> lcm;
  std::optional<aloft::bus::SignedBus> bus;
  const std::string url = !lcm_url.empty()                 ? lcm_url
                          : !config.daemon.lcm_url.empty() ? config.daemon.lcm_url
                                                           : aloft::cli::default_lcm_url();
  if (!log_file.empty()) {
    aloft::view::LoadedLog loaded = aloft::view::load_log(log_file);
    if (!loaded.error.empty()) {
      std::cerr << "aloft-view: " << loaded.error << '\n';
      return aloft::cli::kExitBadInput;
    }
    // A recorded signed bus: its trailers cut off, unverified (a log's timestamps are all old,
    // and a record is read, not obeyed).
    for (aloft::view::LogEvent& event : loaded.events) {
      event.data.resize(aloft::bus::payload_size_bytes(event.data));
    }
    log->info("replaying {}: {} events", log_file, loaded.events.size());
    for (const std::string& note : loaded.notes) log->warn("{}", note);
    hub.start_replay(std::move(loaded.events));
  } else {
    lcm.emplace(url);
    if (!lcm->good()) {
      std::cerr << "aloft-view: cannot start LCM on '" << url << "'\n";
      return 1;
    }
    const bool verifying = bus_key.has_value();
    bus.emplace(*lcm, std::move(bus_key), aloft::bus::kLinkAloftView);
    if (verifying) {
      log->info("verifying the bus: only validly signed, fresh messages are shown");
    } else {
      log->warn(
          "no --bus-key: NOT verifying the bus; anything on it is shown as if true (a "
          "signed bus is read, its signatures unchecked)");
    }
  }

  httplib::Server server;
  server.new_task_queue = [] { return new httplib::ThreadPool(kHttpThreads); };
  if (!server.set_mount_point("/", root->string())) {
    std::cerr << "aloft-view: cannot serve the folder " << *root << '\n';
    return aloft::cli::kExitBadInput;
  }
  server.Get("/state", [&hub](const httplib::Request&, httplib::Response& response) {
    response.set_header("Cache-Control", "no-cache");
    response.set_content(hub.state_text(), "application/json");
  });
  server.Get("/events", [&hub, log](const httplib::Request&, httplib::Response& response) {
    serve_events(hub, response, log);
  });
  server.Post("/control", [&hub](const httplib::Request& request, httplib::Response& response) {
    serve_control(hub, request, response);
  });
  int port = address->port;
  if (port == 0) {
    port = server.bind_to_any_port(address->host);
  } else if (!server.bind_to_port(address->host, port)) {
    port = -1;
  }
  if (port < 0) {
    std::cerr << "aloft-view: cannot listen on " << http
              << " (in use, not an address of this machine, or not allowed)\n";
    return 1;
  }

  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  std::atomic<bool> stop{false};
  if (bus) subscribe(*bus, hub);
  std::thread feeder = bus ? std::thread([&] { listen(*lcm, *bus, stop, *log); })
                           : std::thread([&] { replay(hub, stop); });
  std::thread watcher([&] {
    const auto start = std::chrono::steady_clock::now();
    while (!g_signalled.load() &&
           std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() <
               max_runtime_s) {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    stop.store(true);
    hub.stop();
    server.stop();
  });
  // Scripts and tools/aloft read this line for the address (PORT 0 included).
  std::cout << "aloft-view: serving http://" << address->host << ':' << port << "/ ("
            << (bus ? "live, LCM '" + url + "'" : "replaying " + log_file) << ")" << std::endl;
  log->info("page from {}", root->string());
  if (address->host != "127.0.0.1" && address->host != "localhost" && address->host != "::1") {
    log->warn(
        "--http {}: the page, /state and /events are open to every machine that can reach "
        "this address (127.0.0.1 keeps them on this one)",
        http);
  }
  server.listen_after_bind();
  g_signalled.store(true);  // the server stopped on its own: end the watcher too
  watcher.join();
  feeder.join();
  log->info("stopped");
  return 0;
}
