// The monitor against a hostile client on the same machine (issue 15): no file a client names
// is read or echoed, no cross-origin or rebound request is obeyed, bodies are capped before they
// are read, and neither event streams nor stalled connections take the API's workers.

#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <httplib.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <nlohmann/json.hpp>
#include <thread>
#include <vector>

#include "served.hpp"

namespace pfnav::monitor {
namespace {

using nlohmann::json;
using std::chrono::milliseconds;

// A connection that sends exactly the bytes given (httplib's client would fix them up).
struct Raw {
  int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  explicit Raw(int port) {
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(static_cast<std::uint16_t>(port));
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    if (::connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) ADD_FAILURE() << "connect";
    timeval t{5, 0};
    ::setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &t, sizeof t);
  }
  ~Raw() { ::close(fd); }
  Raw(const Raw&) = delete;
  Raw& operator=(const Raw&) = delete;
  bool send(const std::string& bytes) const {
    return ::send(fd, bytes.data(), bytes.size(), MSG_NOSIGNAL) ==
           static_cast<ssize_t>(bytes.size());
  }
  // Until the server closes, or `want` shows up, or the timeout.
  std::string read(const std::string& want = "") const {
    std::string got;
    char buffer[4096];
    for (;;) {
      const auto n = ::recv(fd, buffer, sizeof buffer, 0);
      if (n <= 0) break;
      got.append(buffer, static_cast<std::size_t>(n));
      if (!want.empty() && got.find(want) != std::string::npos) break;
    }
    return got;
  }
  int status() const {
    const auto r = read("\r\n");
    return r.size() > 12 ? std::stoi(r.substr(9, 3)) : 0;
  }
};

std::string get(const std::string& path, const std::string& host = "127.0.0.1") {
  return "GET " + path + " HTTP/1.1\r\nHost: " + host + "\r\nConnection: close\r\n\r\n";
}

TEST(MonitorProtections, NoPathAClientNamesIsReadOrEchoed) {
  const auto secret_file = ::testing::TempDir() + "/pfnav-secret.yaml";
  std::ofstream(secret_file) << "root:x:0:0:the first line of a secret\n";
  ServerOptions o;
  o.token = "t0ken";
  Served s(o);
  auto c = s.client();
  c.set_bearer_token_auth("t0ken");
  for (const std::string& name : {secret_file, std::string("/etc/passwd"), std::string("/dev/zero"),
                                  std::string("/dev/stdin"), std::string("../worlds/config2"),
                                  std::string("config2.yaml"), std::string("%2Fetc%2Fshadow")}) {
    const auto r = c.Get("/api/world?name=" + httplib::detail::encode_query_param(name));
    ASSERT_TRUE(r) << name;
    EXPECT_EQ(r->status, 404) << name;
    EXPECT_EQ(r->body.find("root:"), std::string::npos) << r->body;
    EXPECT_EQ(r->body.find("secret"), std::string::npos) << r->body;
    const auto reset = c.Post("/api/control", json{{"command", "reset"}, {"world", name}}.dump(),
                              "application/json");
    EXPECT_EQ(reset->status, 400) << name;
    EXPECT_EQ(reset->body.find("root:"), std::string::npos) << reset->body;
  }
  EXPECT_EQ(json::parse(c.Get("/api/world?name=config2")->body)["name"], "config2");  // shipped
  // Reads need the token too.
  EXPECT_EQ(s.client().Get("/api/world?name=config2")->status, 401);
  EXPECT_EQ(s.client().Get("/api/events")->status, 401);
}

TEST(MonitorProtections, AWorldTheServerWasStartedWithIsServedByItsName) {
  const auto file = ::testing::TempDir() + "/pfnav-extra-world.yaml";
  std::ifstream in(std::string(PFNAV_SOURCE_DIR) + "/worlds/empty.yaml");
  std::ofstream(file) << in.rdbuf();
  ServerOptions o;
  o.worlds = {file};
  Served s(o);
  const auto r = s.client().Get("/api/world?name=" + httplib::detail::encode_query_param(file));
  EXPECT_EQ(r->status, 200) << r->body;
}

TEST(MonitorProtections, ForeignHostsAndCrossOriginWritesAreRefused) {
  Served s;
  Raw evil(s.port);
  evil.send(get("/api/state", "evil.example"));  // DNS rebinding
  EXPECT_EQ(evil.status(), 421);
  for (const std::string& host :
       {std::string("127.0.0.1"), "localhost:" + std::to_string(s.port), std::string("[::1]:80")}) {
    Raw ok(s.port);
    ok.send(get("/api/state", host));
    EXPECT_EQ(ok.status(), 200) << host;
  }
  const auto post = [&](const std::string& headers, const std::string& body) {
    Raw r(s.port);
    r.send("POST /api/control HTTP/1.1\r\nHost: 127.0.0.1:" + std::to_string(s.port) + "\r\n" +
           headers + "Content-Length: " + std::to_string(body.size()) +
           "\r\nConnection: close\r\n\r\n" + body);
    return r.status();
  };
  const std::string step = R"({"command":"step"})";
  const auto cycle = [&] {
    return json::parse(s.client().Get("/api/state")->body)["state"]["cycle"].get<int>();
  };
  const int before = cycle();
  // A page of another site: a "simple" text/plain POST, and a JSON one with its Origin.
  EXPECT_EQ(post("Origin: http://evil.example\r\nContent-Type: text/plain\r\n", step), 403);
  EXPECT_EQ(post("Content-Type: text/plain\r\n", step), 415);
  EXPECT_EQ(post("Origin: http://evil.example\r\nContent-Type: application/json\r\n", step), 403);
  EXPECT_EQ(cycle(), before);  // none of them stepped
  // The dashboard itself (same origin) and a script (no Origin) are obeyed.
  EXPECT_EQ(post("Origin: http://127.0.0.1:" + std::to_string(s.port) +
                     "\r\nContent-Type: application/json\r\n",
                 step),
            200);
  EXPECT_EQ(post("Content-Type: application/json\r\n", step), 200);
  // A preflight gets no CORS permission.
  Raw options(s.port);
  options.send(
      "OPTIONS /api/control HTTP/1.1\r\nHost: 127.0.0.1\r\nOrigin: http://evil.example"
      "\r\nAccess-Control-Request-Method: POST\r\nConnection: close\r\n\r\n");
  const auto answer = options.read();
  EXPECT_NE(answer.find("HTTP/1.1 204"), std::string::npos) << answer;
  EXPECT_EQ(answer.find("Access-Control-Allow-Origin"), std::string::npos) << answer;
}

TEST(MonitorProtections, BodiesAreCappedBeforeTheyAreReadAndAuthenticatedFirst) {
  ServerOptions o;
  o.token = "t0ken";
  Served s(o);
  // A chunked body of 50 MB: refused at the headers, nothing of it read.
  {
    Raw r(s.port);
    r.send(
        "POST /api/control HTTP/1.1\r\nHost: 127.0.0.1\r\nAuthorization: Bearer t0ken\r\n"
        "Content-Type: application/json\r\nTransfer-Encoding: chunked\r\n\r\n");
    std::string chunk = "100000\r\n" + std::string(0x100000, 'x') + "\r\n";
    for (int i = 0; i < 3; ++i) r.send(chunk);  // the answer is already there
    EXPECT_EQ(r.status(), 411);
  }
  // A 30 MB body without the token: 401 before a byte of it is read.
  {
    Raw r(s.port);
    r.send(
        "POST /api/control HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Type: application/json\r\n"
        "Content-Length: 31457280\r\n\r\n");
    EXPECT_EQ(r.status(), 401);
  }
  {
    Raw r(s.port);
    r.send(
        "POST /api/control HTTP/1.1\r\nHost: 127.0.0.1\r\nAuthorization: Bearer t0ken\r\n"
        "Content-Type: application/json\r\nContent-Length: 31457280\r\n\r\n");
    EXPECT_EQ(r.status(), 413);
  }
  // Invalid UTF-8 in a body: a 400 that says where, not a 500.
  auto c = s.client();
  c.set_bearer_token_auth("t0ken");
  const auto r =
      c.Post("/api/control", std::string("{\"command\": \"st\xff\xfe\"}"), "application/json");
  EXPECT_EQ(r->status, 400);
  EXPECT_NE(r->body.find("not UTF-8 (byte 16)"), std::string::npos) << r->body;
}

TEST(MonitorProtections, StreamsAndStalledClientsLeaveTheApiAnswering) {
  ServerOptions o;
  o.max_streams = 16;
  Served s(o);
  std::vector<std::unique_ptr<Raw>> streams;
  int refused = 0;
  for (int i = 0; i < 50; ++i) {
    streams.push_back(std::make_unique<Raw>(s.port));
    streams.back()->send("GET /api/events HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n");
    const auto head = streams.back()->read("\r\n\r\n");
    if (head.rfind("HTTP/1.1 503", 0) == 0) ++refused;
  }
  EXPECT_EQ(refused, 50 - 16);
  // 40 slowloris connections: half a request line each, then nothing.
  std::vector<std::unique_ptr<Raw>> stalled;
  for (int i = 0; i < 40; ++i) {
    stalled.push_back(std::make_unique<Raw>(s.port));
    stalled.back()->send("GET /api/state HTTP/1.1\r\nHost: 127.");
  }
  std::this_thread::sleep_for(milliseconds(100));
  const auto start = std::chrono::steady_clock::now();
  auto c = s.client();
  const auto state = c.Get("/api/state");
  ASSERT_TRUE(state);
  EXPECT_EQ(state->status, 200);
  const auto control = c.Post("/api/control", R"({"command":"step"})", "application/json");
  ASSERT_TRUE(control);
  EXPECT_EQ(control->status, 200);
  EXPECT_LT(std::chrono::steady_clock::now() - start, milliseconds(1500));
  // A stalled connection is cut after the read timeout (2 s between bytes).
  const auto cut = stalled.front()->read();
  EXPECT_EQ(cut.find("200 OK"), std::string::npos);
  // Closing streams frees their slots.
  streams.clear();
  std::this_thread::sleep_for(milliseconds(1200));
  Raw again(s.port);
  again.send("GET /api/events HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n");
  EXPECT_EQ(again.read("\r\n").rfind("HTTP/1.1 200", 0), 0u);
}

}  // namespace
}  // namespace pfnav::monitor
