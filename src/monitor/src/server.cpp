#include "pfnav/monitor/server.hpp"

#include <httplib.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>

#include "pfnav/common/diagnostic.hpp"
#include "pfnav/monitor/embedded_assets.hpp"
#include "pfnav/world/world.hpp"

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

constexpr int kWorkerThreads = 32;  // each event stream holds one: 10 dashboards and room
constexpr int kSendBufferBytes = 16 * 1024;

void reply_error(httplib::Response& res, int status, const std::string& why) {
  res.status = status;
  res.set_content(nlohmann::json{{"error", why}}.dump(), "application/json");
}

bool loopback(const std::string& host) {
  return host == "127.0.0.1" || host == "localhost" || host == "::1";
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
  http_->new_task_queue = [] { return new httplib::ThreadPool(kWorkerThreads); };
  http_->set_payload_max_length(64 * 1024);
  // A small send buffer bounds how far a slow client lags: its stream blocks after a few
  // cycles, and the next cycle it gets is the newest (it skips the rest).
  // No Nagle: an event goes out at once, not after the client's delayed ACK (~40 ms).
  http_->set_socket_options([](socket_t sock) {
    int yes = 1, buffer = kSendBufferBytes;
    ::setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
    ::setsockopt(sock, SOL_SOCKET, SO_SNDBUF, &buffer, sizeof buffer);
    ::setsockopt(sock, IPPROTO_TCP, TCP_NODELAY, &yes, sizeof yes);
  });
  routes();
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
  auto& s = *http_;
  s.Get("/api/net", [this](const httplib::Request&, httplib::Response& res) {
    res.set_content(mission_.net_json(), "application/json");
  });
  s.Get("/api/world", [this](const httplib::Request& req, httplib::Response& res) {
    if (!req.has_param("name")) return res.set_content(mission_.world_json(), "application/json");
    try {  // another world, for a replayed log
      res.set_content(
          world_json(world::read_world_file(world::resolve_world(req.get_param_value("name")))),
          "application/json");
    } catch (const InputError& e) {
      reply_error(res, 404, e.what());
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
    res.set_content(j.dump(), "application/json");
  });
  s.Get("/api/events", [this](const httplib::Request&, httplib::Response& res) {
    res.set_header("Cache-Control", "no-cache");
    auto last = std::make_shared<std::uint64_t>(0);
    res.set_chunked_content_provider(
        "text/event-stream", [this, last](std::size_t, httplib::DataSink& sink) {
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
  s.Post("/api/control", [this](const httplib::Request& req, httplib::Response& res) {
    if (!o_.token.empty() && req.get_header_value("Authorization") != "Bearer " + o_.token)
      return reply_error(res, 401, "the controls need 'Authorization: Bearer TOKEN'");
    nlohmann::json body;
    try {
      body = nlohmann::json::parse(req.body);
    } catch (const nlohmann::json::exception& e) {
      return reply_error(res, 400, std::string("the body is not JSON: ") + e.what());
    }
    if (!body.is_object() || !body.contains("command") || !body["command"].is_string())
      return reply_error(res, 400,
                         "expected {\"command\": \"start\" | \"pause\" | \"step\" | "
                         "\"reset\" | \"fire\" | \"fault\" | \"speed\", ...}");
    const auto command = body["command"].get<std::string>();
    const auto text = [&](const char* key) -> std::optional<std::string> {
      if (!body.contains(key) || !body[key].is_string()) return std::nullopt;
      return body[key].get<std::string>();
    };
    try {
      if (command == "start") {
        mission_.start();
      } else if (command == "pause") {
        mission_.pause();
      } else if (command == "step") {
        mission_.step();
      } else if (command == "reset") {
        mission_.reset(text("world").value_or(""));
      } else if (command == "fire") {
        const auto t = text("transition");
        if (!t) return reply_error(res, 400, "fire needs \"transition\": \"T...\"");
        if (!mission_.fire(*t)) return reply_error(res, 409, *t + " is not enabled");
      } else if (command == "fault") {
        const auto f = text("fault");
        if (!f) return reply_error(res, 400, "fault needs \"fault\": \"fall\"");
        mission_.inject_fault(*f);
      } else if (command == "speed") {
        if (!body.contains("speed") || !body["speed"].is_number() ||
            !(body["speed"].get<double>() > 0 && body["speed"].get<double>() <= 1000))
          return reply_error(res, 400, "speed needs \"speed\": a number in (0, 1000]");
        mission_.set_speed(body["speed"].get<double>());
      } else {
        return reply_error(res, 400, "unknown command '" + command + "'");
      }
    } catch (const InputError& e) {
      return reply_error(res, 400, e.what());
    }
    res.set_content(nlohmann::json{{"ok", true}, {"running", mission_.running()}}.dump(),
                    "application/json");
  });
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
  s.set_error_handler([](const httplib::Request& req, httplib::Response& res) {
    if (res.body.empty()) {
      nlohmann::json j{{"error", "no such resource: " + req.method + " " + req.path}};
      res.set_content(j.dump(), "application/json");
    }
  });
  s.set_exception_handler(
      [](const httplib::Request&, httplib::Response& res, std::exception_ptr e) {
        std::string what = "internal error";
        try {
          std::rethrow_exception(e);
        } catch (const std::exception& x) {
          what = x.what();
        } catch (...) {
        }
        reply_error(res, 500, what);
      });
}

}  // namespace pfnav::monitor
