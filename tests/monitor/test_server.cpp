// The monitor API over real HTTP: every endpoint, the controls and their errors, the token,
// and the event stream (a slow client skips cycles; the control loop does not wait for it).

#include <gtest/gtest.h>
#include <httplib.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <thread>

#include "pfnav/common/diagnostic.hpp"
#include "pfnav/link/emulator.hpp"
#include "pfnav/link/linked_robot.hpp"
#include "pfnav/monitor/embedded_assets.hpp"
#include "pfnav/monitor/server.hpp"
#include "pfnav/robot/body.hpp"
#include "served.hpp"

namespace pfnav::monitor {
namespace {

using nlohmann::json;

TEST(MonitorApi, TheNetHasItsPlacesTransitionsAndArcs) {
  Served s;
  auto c = s.client();
  const auto r = c.Get("/api/net");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 200);
  const auto net = json::parse(r->body);
  EXPECT_EQ(net["places"].size(), 22u);  // the robust net
  EXPECT_EQ(net["transitions"].size(), 53u);
  EXPECT_EQ(net["places"][0]["id"], "P1");
  EXPECT_EQ(net["initial_marking"]["P1"], 1);
  EXPECT_GT(net["arcs"].size(), 100u);
  // What the mission bound, for the dashboard's "why is this not firing": P2 searches, T2's
  // guard is the text of the mission file.
  EXPECT_EQ(net["places"][1]["activity"], "search");
  EXPECT_EQ(net["places"][1]["color"].get<std::string>().size(), 7u);  // "#rrggbb", as the SVG's
  EXPECT_NE(net["transitions"][1]["guard"].get<std::string>().find("target_visible"),
            std::string::npos);
  // The FIS for the dashboard: the rules' text in the log's order, sampled memberships, the
  // control surfaces (action and walk over front × left at five values of right).
  const auto fis = json::parse(c.Get("/api/fis")->body);
  ASSERT_EQ(fis["rules"].size(), 36u);
  EXPECT_EQ(fis["rules"][0].get<std::string>().rfind("if front is", 0), 0u);
  EXPECT_EQ(fis["inputs"][0]["name"], "front");
  EXPECT_EQ(fis["inputs"][0]["terms"][0]["membership"].size(), 111u);
  EXPECT_DOUBLE_EQ(fis["inputs"][0]["terms"][0]["membership"][0].get<double>(),
                   1.0);  // VeryClose at 20
  EXPECT_TRUE(fis["outputs"][0]["categorical"].get<bool>());
  ASSERT_EQ(fis["surfaces"].size(), 10u);
  EXPECT_EQ(fis["surfaces"][0]["values"].size(), 32u * 32u);
  EXPECT_EQ(fis["surfaces"][9]["output"], "walk");
  EXPECT_DOUBLE_EQ(fis["surfaces"][4]["held"]["right"].get<double>(), 130.0);
  const auto world = json::parse(c.Get("/api/world")->body);
  EXPECT_EQ(world["name"], "config1");
  EXPECT_DOUBLE_EQ(world["width"].get<double>(), 2.0);
  EXPECT_EQ(world["obstacles"].size(), 2u);
  EXPECT_EQ(world["obstacles"][0].size(), 4u);  // a box: four corners
  EXPECT_EQ(json::parse(c.Get("/api/world?name=config2")->body)["name"], "config2");
  EXPECT_EQ(c.Get("/api/world?name=atlantis")->status, 404);
}

TEST(MonitorApi, StepAndFireChangeTheState) {
  Served s;
  auto c = s.client();
  const auto before = json::parse(c.Get("/api/state")->body);
  EXPECT_EQ(before["running"], false);
  EXPECT_EQ(before["state"]["cycle"], 0);
  // Fire T1 by hand (the operator's instruction), then step once: the token is in P2.
  ASSERT_EQ(s.control({{"command", "fire"}, {"transition", "T1"}})->status, 200);
  const auto not_enabled = s.control({{"command", "fire"}, {"transition", "T9"}});
  EXPECT_EQ(not_enabled->status, 409);
  EXPECT_NE(not_enabled->body.find("T9 is not enabled"), std::string::npos);
  ASSERT_EQ(s.control({{"command", "step"}})->status, 200);
  const auto after = json::parse(c.Get("/api/state")->body);
  EXPECT_GT(after["sequence"].get<int>(), before["sequence"].get<int>());
  EXPECT_EQ(after["state"]["cycle"], 1);
  EXPECT_EQ(after["state"]["place"], "P2");
  EXPECT_EQ(after["summary"]["fired"][0], "T1");
  // Start, let it run, pause; reset to another world.
  ASSERT_EQ(s.control({{"command", "start"}})->status, 200);
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  ASSERT_EQ(s.control({{"command", "pause"}})->status, 200);
  EXPECT_GT(json::parse(c.Get("/api/state")->body)["state"]["cycle"].get<int>(), 1);
  ASSERT_EQ(s.control({{"command", "reset"}, {"world", "config2"}})->status, 200);
  const auto fresh = json::parse(c.Get("/api/state")->body);
  EXPECT_EQ(fresh["world"], "config2");
  EXPECT_EQ(fresh["state"]["cycle"], 0);
  ASSERT_EQ(s.control({{"command", "fault"}, {"fault", "fall"}})->status, 200);
  ASSERT_EQ(s.control({{"command", "speed"}, {"speed", 5}})->status, 200);
  EXPECT_EQ(json::parse(c.Get("/api/state")->body)["speed"], 5.0);
  EXPECT_TRUE(fresh["map"].is_object());  // the default (map) mission keeps one
}

TEST(MonitorApi, AMapMissionsStateCarriesItsMap) {
  auto run = Served::options();
  run.mission = "map";
  Served s({}, 1000, run);
  for (int k = 0; k < 20; ++k) ASSERT_EQ(s.control({{"command", "step"}})->status, 200);
  const auto state = json::parse(s.client().Get("/api/state")->body);
  const auto& map = state["map"];
  ASSERT_TRUE(map.is_object());
  const auto cells = map["cells"].get<std::string>();
  EXPECT_EQ(cells.size(), map["columns"].get<std::size_t>() * map["rows"].get<std::size_t>());
  EXPECT_NE(cells.find('.'), std::string::npos);
}

TEST(MonitorApi, BadRequestsGetA4xxWithAReason) {
  Served s;
  auto c = s.client();
  const auto bad = [&](const std::string& body, int status, const std::string& reason) {
    const auto r = c.Post("/api/control", body, "application/json");
    ASSERT_TRUE(r);
    EXPECT_EQ(r->status, status) << body;
    EXPECT_NE(json::parse(r->body)["error"].get<std::string>().find(reason), std::string::npos)
        << r->body;
  };
  bad("{not json", 400, "not JSON");
  bad("[1,2]", 400, "expected {\"command\"");
  bad(R"({"command": 3})", 400, "expected {\"command\"");
  bad(R"({"command": "dance"})", 400, "unknown command 'dance'");
  bad(R"({"command": "fire"})", 400, "fire needs");
  bad(R"({"command": "fire", "transition": "T99"})", 400, "no such transition");
  bad(R"({"command": "fault", "fault": "meteor"})", 400, "unknown fault");
  bad(R"({"command": "speed", "speed": -1})", 400, "speed needs");
  bad(R"({"command": "reset", "world": "atlantis"})", 400, "no such world");
  bad(R"({"command": "reset", "world": "/etc/passwd"})", 400, "no such world");
  const auto missing = c.Get("/api/nothing");
  EXPECT_EQ(missing->status, 404);
  EXPECT_NE(missing->body.find("no such resource"), std::string::npos);
  EXPECT_EQ(c.Post("/api/control", std::string(100 * 1024, 'x'), "application/json")->status,
            413);  // too large
  // Still serving after all that.
  EXPECT_EQ(c.Get("/api/state")->status, 200);
}

TEST(MonitorApi, ATokenGuardsTheControlsAndIsNeededOffLoopback) {
  ServerOptions o;
  o.token = "s3cret";
  Served s(o);
  EXPECT_EQ(s.control({{"command", "step"}})->status, 401);
  EXPECT_EQ(s.control({{"command", "step"}}, "wrong")->status, 401);
  EXPECT_EQ(s.control({{"command", "step"}}, "s3cret")->status, 200);
  EXPECT_EQ(s.client().Get("/api/state")->status, 401);  // reading needs it too
  auto c = s.client();
  c.set_bearer_token_auth("s3cret");
  EXPECT_EQ(c.Get("/api/state")->status, 200);
  EXPECT_EQ(s.client().Get("/api/net?token=s3cret")->status, 200);  // for EventSource
  EXPECT_EQ(s.client().Get("/api/net?token=s3creT")->status, 401);
  LiveMission m(Served::options());
  ServerOptions open;
  open.host = "0.0.0.0";
  EXPECT_THROW(MonitorServer(m, open), InputError);
}

TEST(MonitorApi, ALinkedRobotsStateCarriesTheLinkStatistics) {
  // A robot emulator over an in-process link; the monitor sees only what comes over it.
  auto [pc, robot_end] = link::make_inproc_pair();
  supervisor::RunOptions run = Served::options();
  const auto setup = supervisor::load_setup(run);
  robot::Body body(setup.body, setup.world, 1);
  link::EmulatorOptions eo;
  eo.speed = 20;
  link::RobotEmulator emulator(*robot_end, body, eo);
  std::atomic<bool> stop{false};
  std::thread serving([&] { emulator.serve(stop); });
  link::LinkedRobot robot(*pc, link::LinkOptions{}.scaled(20));
  ASSERT_TRUE(robot.connect(std::chrono::milliseconds(2000)));
  run.robot = &robot;
  {
    Served s({}, 20, run);
    for (int k = 0; k < 5; ++k) ASSERT_EQ(s.control({{"command", "step"}})->status, 200);
    const auto state = json::parse(s.client().Get("/api/state")->body)["state"];
    EXPECT_FALSE(state.contains("true_pose"));  // the truth is the robot's
    ASSERT_TRUE(state.contains("link"));
    EXPECT_GT(state["link"]["commands"].get<double>(), 0);
    EXPECT_EQ(s.control({{"command", "fault"}, {"fault", "fall"}})->status, 400);  // not here
  }
  stop.store(true);
  serving.join();
}

TEST(MonitorApi, EventsStreamEveryCycleAndASlowClientSkips) {
  supervisor::RunOptions long_run;  // the corridor: a thousand cycles, more than 1.5 s at 200/s
  long_run.world = "corridor";
  Served s({}, 1000, long_run);
  ASSERT_EQ(s.control({{"command", "start"}})->status, 200);
  auto c = s.client();
  // A client with a small receive window, so that the stream backs up to the server soon.
  c.set_socket_options([](socket_t sock) {
    int buffer = 4096;
    ::setsockopt(sock, SOL_SOCKET, SO_RCVBUF, &buffer, sizeof buffer);
  });
  std::vector<long> ids;
  std::string buffer;
  // The client stalls once, until the loop is far ahead of what it read (more cycles than the
  // kernel's buffers on both ends can hold: the client's window is 4 KiB), then reads on. A
  // deadline in cycles, not in wall time, so that a loaded machine cannot make the loop look slow.
  const auto sequence = [&] {
    return json::parse(s.client().Get("/api/state")->body)["sequence"].get<long>();
  };
  long stalled_at = -1;
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  c.Get("/api/events", [&](const char* data, std::size_t size) {
    buffer.append(data, size);
    for (std::size_t at; (at = buffer.find("\n\n")) != std::string::npos;) {
      const auto event = buffer.substr(0, at);
      buffer.erase(0, at + 2);
      if (event.rfind("id: ", 0) == 0) {
        ids.push_back(std::stol(event.substr(4)));
        const auto data_at = event.find("data: ");
        EXPECT_NE(data_at, std::string::npos);
        EXPECT_TRUE(json::parse(event.substr(data_at + 6)).contains("marking"));
      }
    }
    if (stalled_at < 0 && !ids.empty()) {
      stalled_at = ids.back();
      while (sequence() < stalled_at + 200 && std::chrono::steady_clock::now() < give_up)
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    const bool read_past_the_stall = !ids.empty() && ids.back() >= stalled_at + 200;
    return !read_past_the_stall && std::chrono::steady_clock::now() < give_up;
  });
  ASSERT_GE(ids.size(), 2u);
  EXPECT_TRUE(std::is_sorted(ids.begin(), ids.end()));
  EXPECT_GE(ids.back(), stalled_at + 200) << "the stream ended before the client caught up";
  // The loop published more cycles than the client read: it skipped, the loop did not wait.
  EXPECT_GT(ids.back() - ids.front() + 1, static_cast<long>(ids.size()));
  EXPECT_GE(sequence(), ids.back());
}

TEST(MonitorApi, TheDashboardIsServedFromTheBinary) {
  Served s;  // no assets directory: the dashboard compiled in
  auto c = s.client();
  const auto index = c.Get("/");
  ASSERT_TRUE(index);
  if (embedded_assets().empty()) {  // built before the dashboard was (`npm run build`)
    EXPECT_EQ(index->status, 404);
    EXPECT_NE(index->body.find("not built"), std::string::npos) << index->body;
    return;
  }
  EXPECT_EQ(index->status, 200);
  EXPECT_EQ(index->get_header_value("Content-Type"), "text/html; charset=utf-8");
  EXPECT_NE(index->body.find("<div"), std::string::npos);
  for (const auto& asset : embedded_assets()) {
    const auto r = c.Get(asset.path);
    ASSERT_TRUE(r) << asset.path;
    EXPECT_EQ(r->status, 200) << asset.path;
    EXPECT_EQ(r->get_header_value("Content-Type"), asset.mime) << asset.path;
    EXPECT_EQ(r->body, std::string(reinterpret_cast<const char*>(asset.data), asset.size));
    // The page refers to its scripts and styles by these paths.
    if (std::string_view(asset.path).starts_with("/assets/")) {
      EXPECT_NE(index->body.find(asset.path), std::string::npos) << asset.path;
    }
  }
  EXPECT_EQ(c.Get("/assets/no-such-file.js")->status,
            404);  // Another directory instead (a fresh `npm run build`); one that does not exist
                   // is an error.
  const auto dir = ::testing::TempDir() + "/assets_" + std::to_string(::getpid());
  std::filesystem::create_directories(dir);
  std::ofstream(dir + "/index.html") << "<p>mine</p>";
  ServerOptions mine;
  mine.assets = dir;
  Served t(mine);
  EXPECT_EQ(t.client().Get("/")->body, "<p>mine</p>");
  ServerOptions missing;
  missing.assets = dir + "/nope";
  supervisor::RunOptions run;
  LiveMission mission(run, 1);
  EXPECT_THROW(MonitorServer(mission, missing), InputError);
}

TEST(LiveMission, ThePublishedStateIsTheLoopsNewestCycleStampedWhenItEnded) {
  supervisor::RunOptions run;
  run.world = "config2";
  LiveMission mission(run, 1000);
  EXPECT_TRUE(mission.pin_loop_to_cpu(0));
  EXPECT_FALSE(mission.pin_loop_to_cpu(-1));
  EXPECT_FALSE(mission.pin_loop_to_cpu(CPU_SETSIZE));
  const auto first = mission.latest();
  mission.start();
  while (mission.loop_stats().cycles < 20)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  mission.pause();
  std::this_thread::sleep_for(std::chrono::milliseconds(100));  // the fan-out thread publishes
  const auto last = mission.latest();
  EXPECT_GT(last.sequence, first.sequence);
  EXPECT_GE(last.at, first.at);
  EXPECT_LE(last.at, std::chrono::steady_clock::now());
  // The loop's newest cycle (serialised by the fan-out thread, after the loop went on).
  const auto summary = json::parse(mission.summary_json());
  EXPECT_EQ(json::parse(*last.json)["cycle"], summary["cycles"]);
  const auto stats = mission.loop_stats();
  EXPECT_GE(stats.cycles, 20u);
  EXPECT_GT(stats.step_cpu_seconds, 0);
  EXPECT_GE(stats.late_seconds, 0);
}

}  // namespace
}  // namespace pfnav::monitor
