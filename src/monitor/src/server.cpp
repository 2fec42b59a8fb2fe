#include "pfnav/monitor/server.hpp"

#include <httplib.h>

#include <arpa/inet.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <iterator>
#include <nlohmann/json.hpp>
#include <optional>

#include "pfnav/common/diagnostic.hpp"
#include "pfnav/common/text.hpp"
#include "pfnav/monitor/embedded_assets.hpp"
#include "pfnav/world/world.hpp"
#include "worker_pool.hpp"

namespace pfnav::monitor {

namespace {

// httplib routes are regular expressions: a path matched as it is written.
std::string literal_pattern(std::string_view path) {
  std::string pattern;
  for (const char ch : path) {
    if (std::string_view(R"(\^$.|?*+()[]{})").find(ch) != std::string_view::npos) pattern += '\\';
    pattern += ch;
  }
  return pattern;
}

constexpr std::size_t kWorkers = 8, kMaxWorkers = 512;  // it grows while all are busy
constexpr int kSendBufferBytes = 16 * 1024;
constexpr std::size_t kMaxBody = 64 * 1024;
constexpr int kReadTimeoutS = 2;  // between two bytes of a request: a stalled sender is cut

void reply_error(httplib::Response& res, int status, const std::string& why) {
  res.status = status;
  // Never a 500 for bytes a client sent: invalid UTF-8 in a reason is replaced, not thrown.
  res.set_content(
      nlohmann::json{{"error", why}}.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace),
      "application/json");
}

// A control command's refusal: the HTTP status and why.
struct Refusal {
  int status;
  std::string why;
};
using WorldLookup = std::function<std::optional<std::string>(const std::string&)>;

std::optional<std::string> text_field(const nlohmann::json& body, const char* key) {
  if (!body.contains(key) || !body[key].is_string()) return std::nullopt;
  return body[key].get<std::string>();
}

std::optional<Refusal> reset_command(LiveMission& m, const nlohmann::json& body,
                                     const WorldLookup& world_file) {
  const auto world = text_field(body, "world").value_or("");
  if (world.empty()) {
    m.reset();
    return std::nullopt;
  }
  const auto file = world_file(world);
  if (!file)
    return Refusal{400,
                   "no such world: a reset takes a shipped world or one the server was started "
                   "with, by name"};
  m.reset(*file);
  return std::nullopt;
}

std::optional<Refusal> fire_command(LiveMission& m, const nlohmann::json& body,
                                    const WorldLookup&) {
  const auto t = text_field(body, "transition");
  if (!t) return Refusal{400, "fire needs \"transition\": \"T...\""};
  if (!m.fire(*t)) return Refusal{409, *t + " is not enabled"};
  return std::nullopt;
}

std::optional<Refusal> fault_command(LiveMission& m, const nlohmann::json& body,
                                     const WorldLookup&) {
  const auto f = text_field(body, "fault");
  if (!f) return Refusal{400, "fault needs \"fault\": \"fall\""};
  m.inject_fault(*f);
  return std::nullopt;
}

std::optional<Refusal> speed_command(LiveMission& m, const nlohmann::json& body,
                                     const WorldLookup&) {
  const auto& v = body.contains("speed") ? body["speed"] : nlohmann::json();
  if (!v.is_number() || !(v.get<double>() > 0 && v.get<double>() <= 1000))
    return Refusal{400, "speed needs \"speed\": a number in (0, 1000]"};
  m.set_speed(v.get<double>());
  return std::nullopt;
}

// The control API's commands (docs/monitor.md); the list is also what a request that names
// none of them is told.
struct ControlCommand {
  const char* name;
  std::optional<Refusal> (*run)(LiveMission&, const nlohmann::json&, const WorldLookup&);
};
const ControlCommand kCommands[] = {
    {"start",
     [](LiveMission& m, const nlohmann::json&, const WorldLookup&) -> std::optional<Refusal> {
       m.start();
       return std::nullopt;
     }},
    {"pause",
     [](LiveMission& m, const nlohmann::json&, const WorldLookup&) -> std::optional<Refusal> {
       m.pause();
       return std::nullopt;
     }},
    {"step",
     [](LiveMission& m, const nlohmann::json&, const WorldLookup&) -> std::optional<Refusal> {
       m.step();
       return std::nullopt;
     }},
    {"reset", reset_command},
    {"fire", fire_command},
    {"fault", fault_command},
    {"speed", speed_command},
};

// {"command": "start" | "pause" | ...}, from the table.
std::string expected_commands() {
  std::string out = "expected {\"command\": ";
  for (std::size_t i = 0; i < std::size(kCommands); ++i)
    out += (i ? " | \"" : "\"") + std::string(kCommands[i].name) + "\"";
  return out + ", ...}";
}

bool loopback(const std::string& host) {
  return host == "127.0.0.1" || host == "localhost" || host == "::1";
}

// Equal strings, in a time that does not depend on where they first differ.
bool same_secret(const std::string& a, const std::string& b) {
  unsigned char diff = a.size() == b.size() ? 0 : 1;
  const std::size_t n = std::max(a.size(), b.size());
  for (std::size_t i = 0; i < n; ++i) {
    const auto x = i < a.size() ? static_cast<unsigned char>(a[i]) : 0;
    const auto y = i < b.size() ? static_cast<unsigned char>(b[i]) : 0;
    diff = static_cast<unsigned char>(diff | (x ^ y));
  }
  return diff == 0;
}

bool is_ip_literal(const std::string& host) {
  unsigned char buffer[sizeof(in6_addr)];
  if (host.size() > 2 && host.front() == '[' && host.back() == ']')
    return inet_pton(AF_INET6, host.substr(1, host.size() - 2).c_str(), buffer) == 1;
  return inet_pton(AF_INET, host.c_str(), buffer) == 1;
}

// "name:port" → "name" ("[::1]:8080" → "[::1]"); lower case.
std::string host_name(std::string host) {
  const auto colon = host.rfind(':');
  if (colon != std::string::npos && host.find(']', colon) == std::string::npos) host.resize(colon);
  for (auto& c : host) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return host;
}

}  // namespace

MonitorServer::MonitorServer(LiveMission& mission, ServerOptions options)
    : mission_(mission), o_(std::move(options)), http_(std::make_unique<httplib::Server>()) {
  if (!loopback(o_.host) && o_.token.empty())
    throw InputError(Diagnostic{o_.host,
                                {},
                                "monitor",
                                "binding an address other than 127.0.0.1 needs --token (the "
                                "controls move a robot)",
                                {}});
  if (!o_.assets.empty() && !std::filesystem::is_directory(o_.assets))
    throw InputError(Diagnostic{o_.assets, {}, "monitor", "--assets: no such directory", {}});
  worlds_ = o_.worlds;
  worlds_.push_back(mission_.world_name());
  http_->new_task_queue = [] { return new GrowingPool(kWorkers, kMaxWorkers); };
  http_->set_payload_max_length(kMaxBody);
  http_->set_read_timeout(kReadTimeoutS, 0);
  http_->set_keep_alive_timeout(kReadTimeoutS);
  // A small send buffer bounds how far a slow client lags: its stream blocks after a few
  // cycles, and the next cycle it gets is the newest (it skips the rest).
  // No Nagle: an event goes out at once, not after the client's delayed ACK (~40 ms).
  http_->set_socket_options([](socket_t sock) {
    int yes = 1, buffer = kSendBufferBytes;
    ::setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
    ::setsockopt(sock, SOL_SOCKET, SO_SNDBUF, &buffer, sizeof buffer);
    ::setsockopt(sock, IPPROTO_TCP, TCP_NODELAY, &yes, sizeof yes);
  });
  protections();
  routes();
}

bool MonitorServer::host_allowed(const std::string& header) const {
  const auto host = host_name(header);
  if (host.empty()) return false;
  if (loopback(host) || host == "[::1]" || is_ip_literal(host) || host == host_name(o_.host))
    return true;
  return std::any_of(o_.allowed_hosts.begin(), o_.allowed_hosts.end(),
                     [&](const std::string& a) { return host_name(a) == host; });
}

bool MonitorServer::authorized(const std::string& header, const std::string& query) const {
  if (o_.token.empty()) return true;
  return same_secret(header, "Bearer " + o_.token) ||
         (!query.empty() && same_secret(query, o_.token));
}

std::optional<std::string> MonitorServer::world_file(const std::string& name) const {
  // Only names, never paths: a world the server was started with, or a shipped one.
  if (std::find(worlds_.begin(), worlds_.end(), name) != worlds_.end())
    return world::resolve_world(name);
  auto shipped = world::shipped_world(name);
  if (shipped.empty()) return std::nullopt;
  return shipped;
}

// Everything a request must pass before it is routed — and before its body is read.
void MonitorServer::protections() {
  http_->set_pre_routing_handler([this](const httplib::Request& req, httplib::Response& res) {
    using Result = httplib::Server::HandlerResponse;
    // DNS rebinding: a page of evil.example resolved to 127.0.0.1 still says Host: evil.example.
    if (!host_allowed(req.get_header_value("Host"))) {
      reply_error(res, 421,
                  "this server answers to localhost names and IP addresses only "
                  "(pfnav serve --allow-host NAME for another)");
      return Result::Handled;
    }
    const bool api = req.path.rfind("/api/", 0) == 0;
    if (req.method == "OPTIONS") {  // no cross-origin use: a preflight gets no CORS headers
      res.status = 204;
      res.set_header("Allow", api && req.path == "/api/control" ? "POST, OPTIONS" : "GET, OPTIONS");
      return Result::Handled;
    }
    if (api && !authorized(req.get_header_value("Authorization"), req.get_param_value("token"))) {
      reply_error(res, 401, "this server needs 'Authorization: Bearer TOKEN'");
      return Result::Handled;
    }
    if (req.method != "GET" && req.method != "HEAD") {
      // CSRF: a browser sends Origin with every cross-origin POST; it must be this server's.
      const auto origin = req.get_header_value("Origin");
      if (!origin.empty() && origin != "http://" + req.get_header_value("Host")) {
        reply_error(res, 403, "cross-origin requests are refused");
        return Result::Handled;
      }
      // A form or a no-cors fetch cannot send this type without a preflight.
      if (req.get_header_value("Content-Type").rfind("application/json", 0) != 0) {
        reply_error(res, 415, "the body must be JSON (Content-Type: application/json)");
        return Result::Handled;
      }
      if (req.has_header("Transfer-Encoding")) {  // chunked: its length is unknown in advance
        reply_error(res, 411, "send the body with a Content-Length (at most 64 KiB)");
        return Result::Handled;
      }
      const auto length = req.get_header_value("Content-Length");
      if (length.size() > 9 || (!length.empty() && std::stoul(length) > kMaxBody)) {
        reply_error(res, 413, "the body is over 64 KiB");
        return Result::Handled;
      }
    }
    return Result::Unhandled;
  });
}

MonitorServer::~MonitorServer() {
  stop();
}

int MonitorServer::bind() {
  const int port = o_.port == 0 ? http_->bind_to_any_port(o_.host) : o_.port;
  if (o_.port != 0 && !http_->bind_to_port(o_.host, o_.port)) {
    throw InputError(Diagnostic{o_.host + ":" + std::to_string(o_.port),
                                {},
                                "monitor",
                                "cannot listen there (in use?)",
                                {}});
  }
  if (port < 0)
    throw InputError(Diagnostic{o_.host, {}, "monitor", "cannot listen on any port", {}});
  return port;
}

void MonitorServer::serve() {
  http_->listen_after_bind();
}

void MonitorServer::stop() {
  stopping_.store(true);
  if (http_->is_running()) http_->stop();
}

void MonitorServer::routes() {
  add_read_routes();
  add_event_stream();
  add_control_route();
  add_assets();
  add_error_handlers();
}

void MonitorServer::add_read_routes() {
  auto& s = *http_;
  s.Get("/api/net", [this](const httplib::Request&, httplib::Response& res) {
    res.set_content(mission_.net_json(), "application/json");
  });
  s.Get("/api/fis", [this](const httplib::Request&, httplib::Response& res) {
    res.set_content(mission_.fis_json(), "application/json");
  });
  s.Get("/api/world", [this](const httplib::Request& req, httplib::Response& res) {
    if (!req.has_param("name")) return res.set_content(mission_.world_json(), "application/json");
    const auto file = world_file(req.get_param_value("name"));  // another, for a replayed log
    if (!file)
      return reply_error(res, 404,
                         "no such world: this server serves the shipped worlds and those it was "
                         "started with, by name");
    try {
      res.set_content(world_json(world::read_world_file(*file)), "application/json");
    } catch (const InputError&) {  // its diagnostic may quote the file: not over the network
      reply_error(res, 500, "that world's file does not read (see the server's own checks)");
    }
  });
  s.Get("/api/state", [this](const httplib::Request&, httplib::Response& res) {
    const auto latest = mission_.latest();
    nlohmann::json j;
    j["sequence"] = latest.sequence;
    j["state"] = nlohmann::json::parse(*latest.json);
    j["summary"] = nlohmann::json::parse(mission_.summary_json());
    j["running"] = mission_.running();
    j["speed"] = mission_.speed();
    j["world"] = mission_.world_name();
    j["map"] = nlohmann::json::parse(mission_.map_json());
    res.set_content(j.dump(), "application/json");
  });
}

void MonitorServer::add_event_stream() {
  auto& s = *http_;
  s.Get("/api/events", [this](const httplib::Request&, httplib::Response& res) {
    if (streams_.fetch_add(1) >= o_.max_streams) {
      streams_.fetch_sub(1);
      res.set_header("Retry-After", "5");
      return reply_error(
          res, 503,
          "too many event streams open (" + std::to_string(o_.max_streams) + "); try again later");
    }
    res.set_header("Cache-Control", "no-cache");
    auto last = std::make_shared<std::uint64_t>(0);
    // The count drops when the stream ends, however it ends (httplib drops the provider).
    auto slot = std::shared_ptr<void>(nullptr, [this](void*) { streams_.fetch_sub(1); });
    res.set_chunked_content_provider(
        "text/event-stream", [this, last, slot](std::size_t, httplib::DataSink& sink) {
          if (stopping_.load()) {
            sink.done();
            return true;
          }
          // The newest cycle only: a slow client skips what it missed, and the control loop
          // never waits for it.
          const auto p = mission_.wait_newer(*last, std::chrono::milliseconds(500));
          std::string chunk;
          if (p.sequence > *last) {
            chunk = "id: " + std::to_string(p.sequence) + "\ndata: " + *p.json + "\n\n";
            *last = p.sequence;
          } else {
            chunk = ": keep-alive\n\n";
          }
          return sink.write(chunk.data(), chunk.size());
        });
  });
}

void MonitorServer::add_control_route() {
  auto& s = *http_;
  s.Post("/api/control", [this](const httplib::Request& req, httplib::Response& res) {
    if (const auto bad = invalid_utf8_at(req.body); bad >= 0)
      return reply_error(res, 400, "the body is not UTF-8 (byte " + std::to_string(bad + 1) + ")");
    nlohmann::json body;
    try {
      body = nlohmann::json::parse(req.body);
    } catch (const nlohmann::json::exception& e) {
      return reply_error(res, 400, std::string("the body is not JSON: ") + e.what());
    }
    if (!body.is_object() || !body.contains("command") || !body["command"].is_string())
      return reply_error(res, 400, expected_commands());
    const auto command = body["command"].get<std::string>();
    try {
      if (!run_command(command, body, res)) return;
    } catch (const InputError& e) {
      return reply_error(res, 400, e.what());
    }
    res.set_content(nlohmann::json{{"ok", true}, {"running", mission_.running()}}.dump(),
                    "application/json");
  });
}

// One control command; false when it was refused (the reply says why).
bool MonitorServer::run_command(const std::string& command, const nlohmann::json& body,
                                httplib::Response& res) {
  const auto* found = std::find_if(std::begin(kCommands), std::end(kCommands),
                                   [&](const ControlCommand& c) { return command == c.name; });
  if (found == std::end(kCommands)) {
    reply_error(res, 400, "unknown command '" + command + "'");
    return false;
  }
  const auto refusal =
      found->run(mission_, body, [this](const std::string& name) { return world_file(name); });
  if (refusal) reply_error(res, refusal->status, refusal->why);
  return !refusal;
}

void MonitorServer::add_assets() {
  auto& s = *http_;
  if (!o_.assets.empty()) {
    s.set_mount_point("/", o_.assets);
  } else if (!embedded_assets().empty()) {
    for (const auto& asset : embedded_assets()) {
      const auto serve = [&asset](const httplib::Request&, httplib::Response& res) {
        res.set_content(reinterpret_cast<const char*>(asset.data), asset.size, asset.mime);
      };
      s.Get(literal_pattern(asset.path), serve);
      if (std::string_view(asset.path) == "/index.html") s.Get("/", serve);
    }
  } else {
    s.Get("/", [](const httplib::Request&, httplib::Response& res) {
      reply_error(res, 404,
                  "the dashboard is not built (web/, `npm run build`); the API is at /api/");
    });
  }
}

void MonitorServer::add_error_handlers() {
  auto& s = *http_;
  s.set_error_handler([](const httplib::Request& req, httplib::Response& res) {
    if (res.body.empty()) {
      nlohmann::json j{{"error", "no such resource: " + req.method + " " + req.path}};
      res.set_content(j.dump(), "application/json");
    }
  });
  s.set_exception_handler(
      [](const httplib::Request&, httplib::Response& res, const std::exception_ptr& e) {
        // The reason stays on the server's side: it may hold what a client should not see.
        try {
          std::rethrow_exception(e);
        } catch (const std::exception& x) {
          std::fprintf(stderr, "pfnav serve: a request failed: %s\n", x.what());
        } catch (...) {
        }
        reply_error(res, 500, "internal error (logged by the server)");
      });
}

}  // namespace pfnav::monitor
