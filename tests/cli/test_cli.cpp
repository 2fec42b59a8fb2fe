// The pfnav command as a user runs it: output, JSON contract, exit codes, diagnostics.

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/file.h>

#include <sys/wait.h>
#include <unistd.h>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "support/net_fixtures.hpp"
#include "support/temp_dir.hpp"

namespace {

struct Run {
  int exit_code;
  std::string out, err;
};

// `command` with its output in files of its own (ctest runs tests in parallel processes).
Run run_command(const std::string& command) {
  static int run_count = 0;
  const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::string stem = ::testing::TempDir() + "/pfnav_" + test->name() + "_" +
                           std::to_string(getpid()) + "_" + std::to_string(++run_count);
  const std::string out = stem + ".out", err = stem + ".err";
  const int status = std::system((command + " >" + out + " 2>" + err).c_str());
  const auto slurp = [](const std::string& path) {
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  };
  return {WEXITSTATUS(status), slurp(out), slurp(err)};
}

Run run(const std::string& args) {
  return run_command(std::string(PFNAV_BINARY) + " " + args);
}

// A shell command line of its own (a ulimit before pfnav, say).
[[maybe_unused]] Run run_shell(const std::string& line) {
  return run_command("sh -c '" + line + "'");
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

std::string write_temp(const std::string& name, const std::string& text) {
  auto path = ::testing::TempDir() + "/" + std::to_string(getpid()) + "_" + name;
  std::ofstream(path) << text;
  return path;
}

TEST(Cli, AnalyzeJsonFollowsTheContract) {
  const auto r = run("analyze --json " + pfnav::testing::paper_net_path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["net"], "furlan2017-supervisor");
  EXPECT_EQ(j["places"], 10);
  EXPECT_EQ(j["transitions"], 14);
  EXPECT_EQ(j["structure"]["pure"], true);
  EXPECT_EQ(j["structure"]["ordinary"], true);
  EXPECT_EQ(j["structure"]["state_machine"], true);
  EXPECT_EQ(j["structure"]["conservative"], true);
  const auto& reach = j["reachability"];
  EXPECT_EQ(reach["complete"], true);
  EXPECT_EQ(reach["markings"], 10);
  EXPECT_EQ(reach["firings"], 14);
  EXPECT_EQ(reach["bounded"], true);
  EXPECT_EQ(reach["bound"], 1);
  EXPECT_EQ(reach["safe"], true);
  EXPECT_EQ(reach["max_tokens_in_marking"], 1);
  EXPECT_EQ(reach["deadlock_count"], 1);
  EXPECT_EQ(reach["deadlocks"], nlohmann::json::parse(R"([{"P8": 1}])"));
  EXPECT_EQ(reach["reversible"], false);
  EXPECT_EQ(reach["unbounded_places"], nlohmann::json::array());
  EXPECT_EQ(j["liveness"]["quasi_live"], true);
  EXPECT_EQ(j["liveness"]["live"], false);
  EXPECT_EQ(j["liveness"]["dead_transitions"], nlohmann::json::array());
  EXPECT_EQ(j["p_invariants"].size(), 1u);
  EXPECT_EQ(j["p_invariants"][0]["P10"], 1);
  EXPECT_EQ(j["t_invariants"].size(), 5u);
  EXPECT_EQ(j["t_invariants"][2], nlohmann::json::parse(R"({"T3": 1, "T4": 1})"));
}

TEST(Cli, MatrixPrintsEquation2) {
  const auto r = run("analyze --matrix " + pfnav::testing::paper_net_path());
  ASSERT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("P2    1  -1   0   0   1   0   0   1   0   0  -1   0   0   1"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("deadlocks             1 {P8: 1}"), std::string::npos);
}

TEST(Cli, DotFileIsWritten) {
  const auto dot = ::testing::TempDir() + "/paper_" + std::to_string(getpid()) + ".dot";
  const auto r = run("analyze --dot " + dot + " " + pfnav::testing::paper_net_path());
  ASSERT_EQ(r.exit_code, 0);
  std::ifstream in(dot);
  std::string first;
  std::getline(in, first);
  EXPECT_EQ(first, "digraph \"furlan2017-supervisor\" {");
}

TEST(Cli, FisPlotDrawsTheControlSurfaceAndSaysWhere) {
  const std::string fll = std::string(PFNAV_SOURCE_DIR) + "/models/wall-follower.fll";
  const auto svg = ::testing::TempDir() + "/surface_" + std::to_string(getpid()) + ".svg";
  const auto r = run("fis plot " + fll + " --surface --output walk --at right=130 --svg " + svg);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "wrote " + svg + "\n");
  std::ifstream in(svg);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("walk over front × left"), std::string::npos);
  EXPECT_NE(text.find("held: right = 130"), std::string::npos);
  const auto bad = run("fis plot " + fll + " --surface --at right=far --svg " + svg);
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("'right=far' is not NAME=NUMBER"), std::string::npos) << bad.err;
  const auto axis = run("fis plot " + fll + " --surface --at front=50 --svg " + svg);
  EXPECT_EQ(axis.exit_code, 2);
  EXPECT_NE(axis.err.find("input 'front' is an axis of the surface"), std::string::npos)
      << axis.err;
  EXPECT_EQ(run("fis plot " + fll + " --output walk --svg " + svg).exit_code, 2);  // not --surface
}

// A file written says where to a person at a terminal, and nothing to a script.
TEST(Cli, WrittenFilesAreNamedOnATerminalOnly) {
  const auto world = ::testing::TempDir() + "/said_" + std::to_string(getpid()) + ".yaml";
  const std::string generate = "world generate --kind rooms --seed 3 --out " + world;
  const auto quiet = run(generate);
  ASSERT_EQ(quiet.exit_code, 0) << quiet.err;
  EXPECT_EQ(quiet.err, "");
  if (std::system("command -v script >/dev/null 2>&1") != 0) GTEST_SKIP() << "no script(1) here";
  // script(1) gives the command a pseudo-terminal and copies what it shows to our stdout.
  const auto seen =
      run_command("script -qec '" + std::string(PFNAV_BINARY) + " " + generate + "' /dev/null");
  EXPECT_EQ(seen.exit_code, 0);
  EXPECT_NE(seen.out.find("pfnav: wrote " + world), std::string::npos) << seen.out;
}

TEST(Cli, FirePrintsTheStateEquation) {
  const auto r = run("fire " + pfnav::testing::paper_net_path() + " T1 T11");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("  (W·s)^T  = (-1 1 0 0 0 0 0 0 0 0)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("  m2^T    = (0 0 0 0 0 0 0 0 1 0)  {P9: 1}"), std::string::npos) << r.out;
  const auto bad = run("fire " + pfnav::testing::paper_net_path() + " T2");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("error: [firing] transition 'T2' is not enabled in marking {P1: 1}"),
            std::string::npos);
}

TEST(Cli, BadPnmlExitsWithTwoAndALocatedMessage) {
  const auto path = write_temp("bad.pnml",
                               "<pnml>\n<net id=\"x\">\n<page id=\"p\">\n<arc id=\"a\" "
                               "source=\"nowhere\" target=\"t\"/>\n</page></net></pnml>\n");
  const auto r = run("analyze " + path);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, path + ":4:1: error: [pnml] arc 'a' has unknown source 'nowhere'\n" + path +
                       ":4:1: error: [pnml] arc 'a' has unknown target 't'\n");
  const auto garbage = write_temp("garbage.pnml", "\x01\x02 not xml at all <<<");
  EXPECT_EQ(run("analyze " + garbage).exit_code, 2);
  EXPECT_EQ(run("analyze /nonexistent.pnml").exit_code, 2);
}

// Every field but the times, whatever the threads: the markings keep one thread's numbering,
// so even the example deadlocks and home markings and the witness traces are the same.
TEST(Cli, AnalyzeAndCheckGiveTheSameAnswersForAnyJobs) {
  const auto net =
      std::string(PFNAV_SOURCE_DIR) + "/tests/data/mcc/Philosophers-PT-000010/model.pnml";
  const auto without_times = [](nlohmann::json j) {
    j.erase("seconds");
    j["reachability"].erase("seconds");
    j["reachability"].erase("components_seconds");
    return j;
  };
  const auto one = run("analyze --json --jobs 1 " + net);
  const auto three = run("analyze --json --jobs 3 " + net);
  ASSERT_EQ(one.exit_code, 0) << one.err;
  ASSERT_EQ(three.exit_code, 0) << three.err;
  const auto a = without_times(nlohmann::json::parse(one.out));
  EXPECT_EQ(a["reachability"]["markings"], 59049);
  EXPECT_EQ(a, without_times(nlohmann::json::parse(three.out)));
  const std::string query = " 'EF (Eat_1 >= 1 && Eat_3 >= 1 && Eat_5 >= 1)' --json";
  const auto trace = [](const ::Run& r) { return nlohmann::json::parse(r.out)[0]["trace"]; };
  const auto t1 = run("check " + net + query + " --jobs 1"),
             t2 = run("check " + net + query + " --jobs 2");
  ASSERT_EQ(t1.exit_code, 0) << t1.err;
  EXPECT_FALSE(trace(t1).empty());
  EXPECT_EQ(trace(t1), trace(t2));
  EXPECT_EQ(run("analyze --jobs 0 " + net).exit_code, 2);
}

TEST(Cli, LimitsMakeTheResultIncomplete) {
  const auto r = run("analyze --json --max-states 3 " + pfnav::testing::paper_net_path());
  EXPECT_EQ(r.exit_code, 3);
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["reachability"]["complete"], false);
  EXPECT_EQ(j["reachability"]["incomplete_reason"], "state limit 3 reached");
  EXPECT_EQ(j["reachability"]["bounded"], nullptr);
}

TEST(Cli, CheckAnswersTextQueriesWithReplayableEvidence) {
  const auto net = pfnav::testing::paper_net_path();
  const auto r = run("check " + net + " 'EF P7' 'forever: F P8' 'AG EF P8' --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j.size(), 3u);
  EXPECT_EQ(j[0]["verdict"], "TRUE");
  EXPECT_EQ(j[1]["id"], "forever");
  EXPECT_EQ(j[1]["verdict"], "FALSE");
  EXPECT_EQ(j[1]["technique"], "EXPLICIT CTL_LABELLING");
  EXPECT_FALSE(j[1]["cycle"].empty());
  EXPECT_EQ(j[2]["verdict"], "TRUE");
  // The witness replays: `pfnav fire` ends in the marking it claims (P7 marked).
  std::string trace;
  for (const auto& t : j[0]["trace"]) trace += " " + t.get<std::string>();
  const auto fired = run("fire " + net + trace);
  ASSERT_EQ(fired.exit_code, 0) << fired.err;
  EXPECT_NE(fired.out.rfind("{P7: 1}"), std::string::npos) << fired.out;
  // A file of queries, text or the contest's XML; limits give exit 3; mistakes exit 2.
  const auto file = write_temp("paper.q", "# paper\nsafe: AG !(P6 && P7)\nG F P1\n");
  const auto both = run("check " + net + " --queries " + file + " --trace");
  EXPECT_EQ(both.exit_code, 0) << both.err;
  EXPECT_NE(both.out.find("FORMULA safe TRUE TECHNIQUES EXPLICIT\n"), std::string::npos)
      << both.out;
  EXPECT_NE(both.out.find("FORMULA " + file + ":3 FALSE TECHNIQUES EXPLICIT LTL_TABLEAU SCC"),
            std::string::npos)
      << both.out;
  EXPECT_EQ(run("check " + net + " 'EF P8' --max-states 2").exit_code, 3);
  const auto bad = run("check " + net + " 'EF P99'");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("query 1:1:4: error: [query] the net has no place 'P99'"),
            std::string::npos)
      << bad.err;
  EXPECT_EQ(run("check " + net).exit_code, 2);  // no query at all
}

TEST(Cli, VerifyPrintsEachPropertyAndFailsWithFour) {
  const auto ok = run("verify robust");
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
  EXPECT_NE(ok.out.find("holds     never_walks_while_fallen: AG !(P6 && P11)"), std::string::npos)
      << ok.out;
  const std::string models = std::string(PFNAV_SOURCE_DIR) + "/models/";
  auto text = read_file(models + "mission-robust.yaml");
  text.replace(text.find("\nnet: "), 6, "\nnet: " + models);
  text.replace(text.find("\nfis: "), 6, "\nfis: " + models);
  const auto mission = write_temp("knock-once.yaml", text + "  knocks_once: G (P7 -> X G !P7)\n");
  const auto fails = run("verify " + mission + " --json");
  EXPECT_EQ(fails.exit_code, 4);
  const auto j = nlohmann::json::parse(fails.out);
  EXPECT_EQ(j.back()["name"], "knocks_once");
  EXPECT_EQ(j.back()["verdict"], "FAILS");
  EXPECT_NE(std::find(j.back()["trace"].begin(), j.back()["trace"].end(), "T20"),
            j.back()["trace"].end());
  // And a run refuses it.
  const auto refused = run("run --mission " + mission);
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_NE(refused.err.find("error: [verify] the net does not have property 'knocks_once'"),
            std::string::npos)
      << refused.err;
}

TEST(Cli, HelpNamesTheSubcommands) {
  const auto r = run("--help");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("analyze"), std::string::npos);
  EXPECT_NE(r.out.find("fire"), std::string::npos);
  EXPECT_NE(r.out.find("check"), std::string::npos);
  EXPECT_NE(r.out.find("verify"), std::string::npos);
  EXPECT_EQ(run("frobnicate").exit_code, 2);
}

}  // namespace

// The mission commands: run's JSON contract, batch's independence of --jobs, resuming and
// sharding, replay.
namespace {

TEST(Cli, RunPrintsTheContractsJson) {
  const auto r = run("run --world config1 --body bioloid-ideal --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* key : {"world", "seed", "success", "outcome", "motions", "sim_time_s",
                          "collisions", "falls", "path_m", "fired"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["outcome"], "target_knocked_down");
  EXPECT_EQ(j["fired"][0], "T1");
  const auto bad = run("run --world nosuch");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("no shipped world of that name"), std::string::npos) << bad.err;
}

TEST(Cli, RunDrivesTheRobotEmulatorOverUdp) {
  const int port = 30000 + static_cast<int>(getpid()) % 20000;
  const std::string uri = "udp://127.0.0.1:" + std::to_string(port);
  const auto pid_file = write_temp("robot.pid", "");
  const auto robot_err = write_temp("robot.err", "");
  // The emulator in the background, as a user would start it in another terminal.
  const std::string start = std::string(PFNAV_BINARY) + " robot --listen " + uri +
                            " --speed 25 --for 60 2>" + robot_err + " & echo $! >" + pid_file;
  ASSERT_EQ(std::system(start.c_str()), 0);
  const auto r = run("run --link " + uri + " --speed 25 --json");
  std::ifstream pid_in(pid_file);
  int pid = 0;
  pid_in >> pid;
  if (pid > 0) ::kill(pid, SIGTERM);
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["outcome"], "target_knocked_down");
  ASSERT_TRUE(j.contains("link"));
  EXPECT_GT(j["link"]["commands"].get<double>(), 10);
  EXPECT_EQ(j["link"]["given_up"].get<double>(), 0);
  // Over an in-process link with the flaky profile, in both directions.
  const auto log = ::testing::TempDir() + "/" + std::to_string(getpid()) + "_linked.log";
  const auto flaky =
      run("run --link inproc --link-faults flaky --speed 25 --json --seed 3 --log " + log);
  ASSERT_EQ(flaky.exit_code, 0) << flaky.err;
  EXPECT_GT(nlohmann::json::parse(flaky.out)["link"]["retransmissions"].get<double>(), 0);
  EXPECT_GT(nlohmann::json::parse(flaky.out)["link"]["loss"].get<double>(), 0.05);
  // Its log replays like a simulated one (every frame and outcome came over the link).
  const auto replay = run("replay " + log);
  EXPECT_EQ(replay.exit_code, 0) << replay.out << replay.err;
}

TEST(Cli, MissionListsEveryActivityAndVariableWithItsDocs) {
  const auto activities = run("mission activities --json");
  ASSERT_EQ(activities.exit_code, 0) << activities.err;
  const auto a = nlohmann::json::parse(activities.out);
  std::set<std::string> names;
  for (const auto& e : a) {
    names.insert(e["name"].get<std::string>());
    EXPECT_FALSE(e["doc"].get<std::string>().empty());
    for (const auto& p : e["parameters"]) {
      EXPECT_FALSE(p["doc"].get<std::string>().empty()) << p;
      EXPECT_TRUE(p.contains("default") && p.contains("min") && p.contains("max") &&
                  p.contains("unit") && p.contains("kind"))
          << p;
    }
  }
  for (const char* n : {"search", "walk_to_goal", "explore", "none"}) EXPECT_TRUE(names.count(n));
  const auto text = run("mission activities");
  EXPECT_NE(text.out.find("walk_to_goal\n  P6: "), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("  reach_cm         number default 19"), std::string::npos) << text.out;
  const auto variables = run("mission variables --json");
  ASSERT_EQ(variables.exit_code, 0) << variables.err;
  const auto v = nlohmann::json::parse(variables.out);
  ASSERT_GE(v.size(), 20u);
  EXPECT_EQ(v[1]["name"], "front");
  EXPECT_EQ(v[1]["outcome"], false);
  EXPECT_EQ(v.back()["outcome"], true);
  EXPECT_EQ(run("mission").exit_code, 2);  // a subcommand is required
}

TEST(Cli, BadLinksAreNamedErrors) {
  const auto scheme = run("run --link tcp://127.0.0.1:1");
  EXPECT_EQ(scheme.exit_code, 2);
  EXPECT_NE(scheme.err.find("tcp://127.0.0.1:1: error: [link] unknown scheme 'tcp'"),
            std::string::npos)
      << scheme.err;
  const auto faults = run("run --link inproc --link-faults nosuch");
  EXPECT_EQ(faults.exit_code, 2);
  EXPECT_NE(faults.err.find("no shipped link fault profile"), std::string::npos) << faults.err;
  const auto listen = run("robot --listen serial:///dev/no-such-tty --for 1");
  EXPECT_EQ(listen.exit_code, 2);
  EXPECT_NE(listen.err.find("/dev/no-such-tty"), std::string::npos) << listen.err;
  // The body bus: a robot needs one of the two ends, a whole speed, and a device that exists.
  const auto neither = run("robot --for 1");
  EXPECT_EQ(neither.exit_code, 2);
  EXPECT_NE(neither.err.find("--listen URI"), std::string::npos) << neither.err;
  const auto both = run("robot --listen udp://127.0.0.1:9 --body-bus serial:///dev/null --for 1");
  EXPECT_EQ(both.exit_code, 2) << both.err;
  EXPECT_NE(both.err.find("excludes"), std::string::npos) << both.err;
  const auto fraction = run("robot --body-bus serial:///dev/null --speed 2.5 --for 1");
  EXPECT_EQ(fraction.exit_code, 2);
  EXPECT_NE(fraction.err.find("whole speed"), std::string::npos) << fraction.err;
  const auto missing = run("robot --body-bus serial:///dev/no-such-pty --for 1");
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("/dev/no-such-pty"), std::string::npos) << missing.err;
}

TEST(Cli, ServeRefusesALoopCpuItCannotHave) {
  const auto r = run("serve --port 0 --loop-cpu 1000");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("pfnav: error: [usage] --loop-cpu: CPU 1000 is not one of"),
            std::string::npos)
      << r.err;
}

TEST(Cli, BatchDoesNotDependOnJobsAndResumesAndShards) {
  const auto one = run("batch --world config1 --runs 12 --jobs 1 --json");
  const auto two = run("batch --world config1 --runs 12 --jobs 2 --json");
  ASSERT_EQ(one.exit_code, 0) << one.err;
  EXPECT_EQ(one.out, two.out);
  const auto j = nlohmann::json::parse(one.out);
  EXPECT_EQ(j["runs"], 12);
  // Interrupted after 5 runs (and a line cut short), then resumed: the same summary.
  const auto full = write_temp("full.jsonl", "");
  ASSERT_EQ(run("batch --world config1 --runs 12 --out " + full).exit_code, 0);
  std::ifstream in(full);
  std::string partial, line;
  for (int k = 0; k < 5 && std::getline(in, line); ++k) partial += line + "\n";
  const auto cut = write_temp("cut.jsonl", partial + "{\"seed\": 11, \"succ");
  const auto resumed = run("batch --world config1 --runs 12 --json --resume --out " + cut);
  EXPECT_EQ(resumed.out, one.out);
  EXPECT_EQ(run("batch merge --json " + cut).out, one.out);
  // Two shards, merged.
  const auto a = write_temp("a.jsonl", ""), b = write_temp("b.jsonl", "");
  ASSERT_EQ(run("batch --world config1 --runs 12 --shard 1/2 --out " + a).exit_code, 0);
  ASSERT_EQ(run("batch --world config1 --runs 12 --shard 2/2 --out " + b).exit_code, 0);
  EXPECT_EQ(run("batch merge --json " + a + " " + b).out, one.out);
  EXPECT_EQ(run("batch --runs 4 --shard 3/2").exit_code, 2);
}

// Progress on stderr with --progress (a test's stderr is no terminal: a line a second, and the
// last); none without it, and the summary on stdout either way.
TEST(Cli, BatchShowsProgressOnStderrWhenAsked) {
  const auto shown = run("batch --world config1 --runs 6 --progress --json");
  ASSERT_EQ(shown.exit_code, 0) << shown.err;
  EXPECT_NE(shown.err.find("batch: 6/6 runs, "), std::string::npos) << shown.err;
  EXPECT_NE(shown.err.find("done in "), std::string::npos) << shown.err;
  EXPECT_EQ(shown.err.find('\r'), std::string::npos);  // not over itself: no terminal
  const auto quiet = run("batch --world config1 --runs 6 --json");
  EXPECT_EQ(quiet.err, "");
  EXPECT_EQ(quiet.out, shown.out);
}

TEST(Cli, BatchRefusesToResumeOrMergeRunsOfAnotherBatch) {
  const auto out = write_temp("params.jsonl", "");
  ASSERT_EQ(run("batch --world config1 --runs 3 --out " + out).exit_code, 0);
  // A resume with another world (or faults) is refused, saying what differs.
  const auto other = run("batch --world config2 --runs 6 --resume --out " + out);
  EXPECT_EQ(other.exit_code, 2);
  EXPECT_NE(other.err.find("world \"config1\" there, \"config2\" here"), std::string::npos)
      << other.err;
  EXPECT_NE(run("batch --world config1 --faults harsh --runs 6 --resume --out " + out)
                .err.find("faults \"none\" there, \"harsh\" here"),
            std::string::npos);
  // Without --resume an --out that has runs is not appended to.
  EXPECT_EQ(run("batch --world config1 --runs 3 --out " + out).exit_code, 2);
  // Shards of two worlds are not merged; nor two results for one seed.
  const auto c2 = write_temp("c2.jsonl", "");
  ASSERT_EQ(run("batch --world config2 --runs 3 --out " + c2).exit_code, 0);
  const auto mixed = run("batch merge " + out + " " + c2);
  EXPECT_EQ(mixed.exit_code, 2);
  EXPECT_NE(mixed.err.find("other parameters"), std::string::npos) << mixed.err;
  std::ifstream in(out);
  std::string text((std::istreambuf_iterator<char>(in)), {});
  auto changed = text;
  const auto at = changed.find("\"motions\":");
  ASSERT_NE(at, std::string::npos);
  changed.insert(at + 11, "1");  // one run's motions, another number
  const auto conflict = write_temp("conflict.jsonl", text + changed.substr(changed.find('\n') + 1));
  const auto twice = run("batch merge " + conflict);
  EXPECT_EQ(twice.exit_code, 2);
  EXPECT_NE(twice.err.find("appears again with another result"), std::string::npos) << twice.err;
}

TEST(Cli, TwoBatchesDoNotWriteOneFileAtOnce) {
  const auto out = write_temp("locked.jsonl", "");
  const int fd = ::open(out.c_str(), O_RDWR);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(::flock(fd, LOCK_EX | LOCK_NB), 0);  // as a running batch holds it
  const auto second = run("batch --world config1 --runs 3 --resume --out " + out);
  EXPECT_EQ(second.exit_code, 2);
  EXPECT_NE(second.err.find("another pfnav batch is writing this file"), std::string::npos)
      << second.err;
  ::close(fd);
  EXPECT_EQ(run("batch --world config1 --runs 3 --resume --out " + out).exit_code, 0);
}

TEST(Cli, AnalyzeThatRunsOutOfMemoryReportsWhatItHasAndExits3) {
#ifdef PFNAV_SANITIZED
  GTEST_SKIP() << "the sanitizers reserve more address space than the limit leaves";
#else
  // 10^6 tokens over three places: 5·10^11 markings. With 1.5 GB of address space the default
  // limit (half the machine's free memory) is never reached: the allocation fails first.
  const auto net = write_temp("million.pnml", R"(<?xml version="1.0"?>
<pnml xmlns="http://www.pnml.org/version-2009/grammar/pnml">
 <net id="million" type="http://www.pnml.org/version-2009/grammar/ptnet"><page id="p">
  <place id="A"><initialMarking><text>1000000</text></initialMarking></place>
  <place id="B"/><place id="C"/><transition id="T1"/><transition id="T2"/>
  <arc id="a1" source="A" target="T1"/><arc id="a2" source="T1" target="B"/>
  <arc id="a3" source="B" target="T2"/><arc id="a4" source="T2" target="C"/>
 </page></net></pnml>
)");
  const auto limited =
      run_shell("ulimit -v 1500000; exec " + std::string(PFNAV_BINARY) + " analyze --json " + net);
  EXPECT_EQ(limited.exit_code, 3) << limited.err;
  const auto j = nlohmann::json::parse(limited.out);
  EXPECT_EQ(j["reachability"]["complete"], false);
  EXPECT_NE(j["reachability"]["incomplete_reason"].get<std::string>().find("out of memory"),
            std::string::npos);
  EXPECT_EQ(j["places"], 3);  // the structural part is all there
#endif
}

// Inputs that were accepted in silence (exit 0) or failed without a place (issue 15, #13, #14).
TEST(Cli, OddInputsAreLocatedErrorsNotSilentSuccesses) {
  const std::string models = std::string(PFNAV_SOURCE_DIR) + "/models/";
  // A lossy conversion is refused, and says what it would lose.
  const auto fis =
      run("fis convert " + models + "wall-follower.fll -o " + write_temp("wf.fis", ""));
  EXPECT_EQ(fis.exit_code, 2);
  EXPECT_NE(fis.err.find("- lock-range: true"), std::string::npos) << fis.err;
  EXPECT_EQ(
      run("fis convert " + models + "wall-follower.fll --lossy -o " + write_temp("wf2.fis", ""))
          .exit_code,
      0);
  EXPECT_EQ(
      run("fis convert " + models + "wall-follower.fll -o " + write_temp("wf.fll", "")).exit_code,
      0);
  // An empty FLL.
  EXPECT_NE(run("fis eval " + write_temp("empty.fll", "") + " --input front=50")
                .err.find("empty.fll:1:1: error: [fll] not a fuzzylite engine"),
            std::string::npos);
  // A log with only its header.
  const auto log = write_temp("full.log", "");
  ASSERT_EQ(run("run --world u-trap --seed 3 --log " + log).exit_code, 0);
  std::ifstream in(log);
  std::string header;
  std::getline(in, header);
  const auto only = run("replay " + write_temp("header.log", header + "\n"));
  EXPECT_EQ(only.exit_code, 2);
  EXPECT_NE(only.err.find("no cycles after its header"), std::string::npos) << only.err;
  // Mission values out of range, at their place.
  const auto paper = read_file(models + "mission-paper.yaml");
  const auto with = [&](const std::string& from, const std::string& to) {
    auto text = paper;
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
    for (const char* key_text : {"net: ", "fis: "})  // the models stay where they are
      text.replace(text.find(key_text), 5, std::string(key_text) + models);
    return write_temp("mission.yaml", text);
  };
  const auto mission_error = [&](const std::string& from, const std::string& to) {
    return run("run --mission " + with(from, to)).err;
  };
  EXPECT_NE(mission_error("reach_cm: 19", "reach_cm: 0")
                .find("'reach_cm' is a number from 5 to 100 cm, not 0"),
            std::string::npos);
  EXPECT_NE(mission_error("sweep_deg: [0, 40", "sweep_deg: [0, 400")
                .find("'sweep_deg' is a number from -90 to 90"),
            std::string::npos);
  EXPECT_NE(mission_error("search_every: 4", "search_every: -4")
                .find("'search_every' is a whole number from 1 to 1000, not -4"),
            std::string::npos);
  // A seed of -1 is not 2^64 - 1.
  EXPECT_EQ(run("run --seed -1").exit_code, 2);
  // A PNML position that is no finite number.
  auto pnml = read_file(pfnav::testing::paper_net_path());
  const auto x = pnml.find("x=\"");
  ASSERT_NE(x, std::string::npos);
  pnml.replace(x, 3, "x=\"1e309");
  const auto dot =
      run("analyze " + write_temp("inf.pnml", pnml) + " --dot " + write_temp("inf.dot", ""));
  EXPECT_EQ(dot.exit_code, 2);
  EXPECT_NE(dot.err.find("a position's x and y are finite numbers"), std::string::npos) << dot.err;
  // A misspelt command.
  EXPECT_NE(run("anlyze x").err.find("did you mean 'analyze'?"), std::string::npos);
  // A world whose name is not UTF-8: refused where it is read, not an internal error later.
  auto world = read_file(std::string(PFNAV_SOURCE_DIR) + "/worlds/empty.yaml");
  world.replace(world.find("name: "), 6, "name: \xff\xfe");
  const auto bad = run("run --json --world " + write_temp("bad-name.yaml", world));
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("not UTF-8 text"), std::string::npos) << bad.err;
}

TEST(Cli, ReplayChecksALoggedRun) {
  const auto log = write_temp("run.jsonl", "");
  ASSERT_EQ(run("run --world u-trap --seed 3 --log " + log).exit_code, 0);
  const auto r = run("replay " + log);
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("every decision the same"), std::string::npos) << r.out;
  EXPECT_EQ(run("replay " + write_temp("junk.jsonl", "hello\n")).exit_code, 2);
}

TEST(Cli, AddFaultsWritesOnlyAProvedNet) {
  const std::string models = std::string(PFNAV_SOURCE_DIR) + "/models/";
  const pfnav::testing::TempDir dir;
  const auto out = dir.path("robust.pnml");
  auto r = run("net add-faults " + models + "supervisor-paper.pnml --spec " + models +
               "fault-handling-robust.yaml -o " + out);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(read_file(out), read_file(models + "supervisor-robust.pnml"));
  EXPECT_NE(r.out.find("wrote " + out), std::string::npos) << r.out;
  // A recovery into the stop place never returns: exit 4, the evidence, and no file.
  const auto bad = dir.file("bad.yaml",
                            "activities: {P2: searching}\n"
                            "faults:\n"
                            "  - {name: stop, kind: stop, from: [P2], place: {id: S, name: s}, "
                            "enter: low}\n"
                            "  - {name: fall, kind: recover, from: [P2], place: {id: F, name: f},"
                            " enter: fell, leave: up, resume: S}\n");
  const auto not_written = dir.path("not-written.pnml");
  r = run("net add-faults " + models + "supervisor-paper.pnml --spec " + bad + " -o " +
          not_written);
  EXPECT_EQ(r.exit_code, 4);
  EXPECT_NE(r.out.find("FAILS     F returns"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("counterexample: T1 T16"), std::string::npos) << r.out;
  EXPECT_NE(r.err.find("a claim fails on the net with faults; nothing written"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(not_written));
  // --force writes it; a located error for a place the net lacks.
  EXPECT_EQ(run("net add-faults " + models + "supervisor-paper.pnml --spec " + bad +
                " --force -o " + not_written)
                .exit_code,
            4);
  EXPECT_TRUE(std::filesystem::exists(not_written));
  const auto typo = dir.file("typo.yaml",
                             "activities: {P2: searching}\nfaults:\n  - {name: s, "
                             "kind: stop, from: [P22], place: {name: s}, enter: x}\n");
  r = run("net add-faults " + models + "supervisor-paper.pnml --spec " + typo);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, typo +
                       ":3:34: error: [faults spec] 'P22' is no place of the net or of an "
                       "earlier fault\n");
}

}  // namespace
