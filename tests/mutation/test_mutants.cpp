// A mutation harness over every reader, through the `pfnav` command as a user runs it: seeded
// mutants of the shipped files (bytes flipped, lines dropped, repeated or swapped, numbers made
// extreme, YAML aliases, XML entities, invalid UTF-8, control bytes, deep nesting, cuts). Each
// mutant must end within 10 s (40 s sanitized) without a signal or an internal error, and a refusal
// must be exit 2 with a `file:line:col: error:` first line. Failing mutants are kept for
// reproduction in the test's temporary directory (named in the failure).

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <random>
#include <regex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace {

namespace fs = std::filesystem;

// PFNAV_MUTANTS=N and PFNAV_MUTANT_SEED=S run more, or others (a longer hunt by hand).
int mutant_count() {
#ifdef PFNAV_SANITIZED
  int n = 60;  // the sanitizers make each run several times slower
#else
  int n = 300;
#endif
  if (const char* e = std::getenv("PFNAV_MUTANTS")) n = std::max(1, std::atoi(e));
  return n;
}
const int kMutants = mutant_count();
const std::uint64_t kSeedBase = [] {
  const char* e = std::getenv("PFNAV_MUTANT_SEED");
  return e ? std::strtoull(e, nullptr, 10) : 0;
}();

const std::string kSource = PFNAV_SOURCE_DIR;

std::string read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

void write(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

fs::path work_dir(const std::string& name) {
  auto dir =
      fs::path(::testing::TempDir()) / ("pfnav-mutants-" + name + "-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir;
}

struct Outcome {
  int status = 0;  // the exit status, or 128 + the signal
  std::string err;
};

// How long a mutant may take before it counts as hung. The sanitizers make a run 10-20x slower
// and CI runs two tests beside the harness's two workers on two cores, so they get more.
#ifdef PFNAV_SANITIZED
constexpr int kHungSeconds = 40;
#else
constexpr int kHungSeconds = 10;
#endif

Outcome run(const std::string& command, const fs::path& stem) {
  const auto err = stem.string() + ".err";
  const std::string line = "timeout -s KILL " + std::to_string(kHungSeconds) + " " + command +
                           " >/dev/null 2>" + err + " </dev/null";
  const int raw = std::system(line.c_str());
  Outcome o;
  o.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
  o.err = read(err);
  fs::remove(err);
  return o;
}

// Numbers a mutant puts where the file had one.
const std::vector<std::string> kExtremeNumbers = {
    "-1",     "0",    "1e309", "nan",        "-inf",       "inf", "99999999999999999999",
    "1e-320", "0x10", "-0",    "4294967296", "2147483648", "1.5", "-999999"};
// What a mutant inserts: YAML aliases and tags, XML entities, invalid UTF-8, control bytes,
// brackets, FLL keywords.
const std::vector<std::string> kNasties = {
    "&a ",
    "*a",
    "&b [*a, *a, *a]",
    "\xff\xfe",
    std::string(1, '\0'),
    "\x1b[2J",
    "{",
    "[",
    "]]]]",
    "<",
    "&amp;",
    "&x;",
    "<!DOCTYPE x [<!ENTITY x SYSTEM \"file:///etc/passwd\">]>",
    "\r",
    "\t",
    ": :",
    "- ",
    "\"",
    "'",
    "#",
    "%",
    "!!binary",
    "? ",
    "\xc3\x28",
    "\xed\xa0\x80",
    "if",
    "then",
    "and",
    "or",
    "with",
    "is",
    "very",
    "(",
    ")"};

// The mutations.
class Mutator {
 public:
  explicit Mutator(std::uint64_t seed) : rng_(seed) {}

  std::string mutate(std::string text) {
    const int rounds = pick(1, 3);
    for (int r = 0; r < rounds; ++r) text = once(std::move(text));
    return text;
  }

 private:
  int pick(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng_); }
  template <class T>
  const T& any_of(const std::vector<T>& items) {
    return items[static_cast<std::size_t>(pick(0, static_cast<int>(items.size()) - 1))];
  }
  // (offset, length) of every match of `pattern` in `text`.
  static std::vector<std::pair<std::size_t, std::size_t>> matches(const std::string& text,
                                                                  const std::regex& pattern) {
    std::vector<std::pair<std::size_t, std::size_t>> found;
    for (auto it = std::sregex_iterator(text.begin(), text.end(), pattern);
         it != std::sregex_iterator(); ++it)
      found.emplace_back(static_cast<std::size_t>(it->position()),
                         static_cast<std::size_t>(it->length()));
    return found;
  }
  std::size_t at(const std::string& s) {
    return s.empty() ? 0 : static_cast<std::size_t>(pick(0, static_cast<int>(s.size()) - 1));
  }

  static std::vector<std::string> lines(const std::string& text) {
    std::vector<std::string> out;
    std::istringstream in(text);
    for (std::string l; std::getline(in, l);) out.push_back(l);
    return out;
  }
  static std::string join(const std::vector<std::string>& ls) {
    std::string out;
    for (const auto& l : ls) out += l + "\n";
    return out;
  }

  std::string once(std::string text) {
    auto ls = lines(text);
    switch (pick(0, 9)) {
      case 0:  // a byte changed
        if (!text.empty()) text[at(text)] = static_cast<char>(pick(0, 255));
        return text;
      case 1:  // a line dropped
        if (!ls.empty()) ls.erase(ls.begin() + pick(0, static_cast<int>(ls.size()) - 1));
        return join(ls);
      case 2:  // a line repeated
        if (!ls.empty()) {
          const auto k = static_cast<std::size_t>(pick(0, static_cast<int>(ls.size()) - 1));
          ls.insert(ls.begin() + static_cast<std::ptrdiff_t>(k), ls[k]);
        }
        return join(ls);
      case 3:  // two lines swapped
        if (ls.size() > 1)
          std::swap(ls[static_cast<std::size_t>(pick(0, static_cast<int>(ls.size()) - 1))],
                    ls[static_cast<std::size_t>(pick(0, static_cast<int>(ls.size()) - 1))]);
        return join(ls);
      case 4:
      case 5: {  // a number made extreme
        static const std::regex number(R"(-?[0-9]+(\.[0-9]+)?)");
        const auto found = matches(text, number);
        if (found.empty()) return text;
        const auto [p, n] = any_of(found);
        text.replace(p, n, any_of(kExtremeNumbers));
        return text;
      }
      case 6:  // something nasty inserted
        text.insert(at(text), any_of(kNasties));
        return text;
      case 7:  // cut short
        text.resize(at(text));
        return text;
      case 8: {  // deep nesting
        const int depth = pick(100, 5000);
        const bool square = pick(0, 1) == 1;
        text.insert(at(text), std::string(static_cast<std::size_t>(depth), square ? '[' : '('));
        return text;
      }
      default: {  // a word replaced by another word of the file
        static const std::regex word(R"([A-Za-z_][A-Za-z_0-9]*)");
        const auto found = matches(text, word);
        if (found.size() < 2) return text;
        const auto a = any_of(found);
        const auto b = any_of(found);
        const auto replacement = text.substr(b.first, b.second);
        text.replace(a.first, a.second, replacement);
        return text;
      }
    }
  }

  std::mt19937_64 rng_;
};

struct Reader {
  Reader(std::string n, std::string e, std::vector<std::string> s, std::string c,
         std::string r = "")
      : name(std::move(n)),
        extension(std::move(e)),
        seeds(std::move(s)),
        command(std::move(c)),
        runtime_refusal(std::move(r)) {}
  std::string name, extension;
  std::vector<std::string> seeds;  // file contents
  // The command line for a file (the file's path is appended where {} stands).
  std::string command;
  // A refusal that is about what the file's values do rather than where they are (a link
  // profile that loses every frame: no robot can answer), accepted without a line.
  std::string runtime_refusal;
};

// Every mutant of `reader` through its command: the failures, described.
std::vector<std::string> check(const Reader& reader, const fs::path& dir) {
  std::vector<std::string> failures;
  std::mutex mutex;
  std::atomic<int> next{0};
  int accepted = 0, refused = 0;
  static const std::regex located(R"(^[^\n]*:[0-9]+:[0-9]+: error: )");
  const auto worker = [&] {
    for (int k; (k = next++) < kMutants;) {
      Mutator m(kSeedBase * 1000003 + static_cast<std::uint64_t>(k) * 7919 +
                std::hash<std::string>{}(reader.name));
      const auto& seed = reader.seeds[static_cast<std::size_t>(k) % reader.seeds.size()];
      const auto stem = dir / (reader.name + "-" + std::to_string(k));
      const auto file = stem.string() + reader.extension;
      write(file, m.mutate(seed));
      std::string command = reader.command;
      command.replace(command.find("{}"), 2, file);
      const auto o = run(command, stem);
      std::string problem;
      if (o.status >= 124)
        problem = o.status == 137 ? "hung (killed after " + std::to_string(kHungSeconds) + " s)"
                                  : "signal " + std::to_string(o.status - 128);
      else if (o.status == 1 || o.err.find("internal error") != std::string::npos)
        problem = "internal error: " + o.err.substr(0, 300);
      else if (o.status == 2 && !std::regex_search(o.err, located) &&
               (reader.runtime_refusal.empty() ||
                o.err.find(reader.runtime_refusal) == std::string::npos))
        problem = "a refusal without file:line:col: " + o.err.substr(0, 300);
      else if (o.status != 0 && o.status != 2 && o.status != 3)
        problem = "exit " + std::to_string(o.status) + ": " + o.err.substr(0, 300);
      std::lock_guard lock(mutex);
      if (o.status == 0 || o.status == 3) ++accepted;
      if (o.status == 2) ++refused;
      if (problem.empty()) {
        fs::remove(file);
      } else {
        failures.push_back(file + ": " + problem);
      }
    }
  };
  std::thread a(worker), b(worker);
  a.join();
  b.join();
  std::cout << reader.name << ": " << kMutants << " mutants, " << accepted << " accepted, "
            << refused << " refused with a located error, " << failures.size() << " failures\n";
  return failures;
}

const std::string kBinary = PFNAV_BINARY;

void expect_no_failures(const Reader& reader) {
  const auto dir = work_dir(reader.name);
  const auto failures = check(reader, dir);
  for (std::size_t i = 0; i < failures.size() && i < 20; ++i) ADD_FAILURE() << failures[i];
  EXPECT_TRUE(failures.empty()) << failures.size() << " of " << kMutants << " mutants failed";
}

std::string mission_seed(const std::string& name) {
  // Absolute paths to the models, so that a mutant in a temporary folder still finds them.
  auto text = read(kSource + "/models/mission-" + name + ".yaml");
  for (const char* key : {"net: ", "fis: "}) {
    const auto at = text.find(key);
    if (at != std::string::npos) text.replace(at, 5, std::string(key) + kSource + "/models/");
  }
  return text;
}

TEST(Mutants, Pnml) {
  expect_no_failures({"pnml",
                      ".pnml",
                      {read(kSource + "/models/supervisor-paper.pnml"),
                       read(kSource + "/models/supervisor-robust.pnml")},
                      kBinary + " analyze {} --max-states 20000 --dot /dev/null"});
}

TEST(Mutants, Fll) {
  expect_no_failures({"fll",
                      ".fll",
                      {read(kSource + "/models/wall-follower.fll"),
                       read(kSource + "/models/wall-follower-near.fll")},
                      kBinary + " fis eval {} --fld " + kSource + "/models/wall-follower.fld"});
}

// The FIS and FCL seeds: the wall follower converted (what a user of MATLAB or IEC 61131-7
// would have).
std::string converted(const std::string& extension) {
  const auto out = work_dir("seeds") / ("wall-follower" + extension);
  const auto r = std::system(
      (kBinary + " fis convert --lossy " + kSource + "/models/wall-follower.fll -o " + out.string())
          .c_str());
  EXPECT_EQ(r, 0);
  return read(out.string());
}

TEST(Mutants, Fis) {
  expect_no_failures({"fis",
                      ".fis",
                      {converted(".fis")},
                      kBinary + " fis eval {} --fld " + kSource + "/models/wall-follower.fld"});
}

TEST(Mutants, Fcl) {
  expect_no_failures({"fcl",
                      ".fcl",
                      {converted(".fcl")},
                      kBinary + " fis eval {} --fld " + kSource + "/models/wall-follower.fld"});
}

TEST(Mutants, World) {
  expect_no_failures(
      {"world",
       ".yaml",
       {read(kSource + "/worlds/config1.yaml"), read(kSource + "/worlds/config2.yaml"),
        read(kSource + "/worlds/corridor.yaml")},
       kBinary + " world show {} --svg /dev/null"});
}

TEST(Mutants, Mission) {
  expect_no_failures({"mission",
                      ".yaml",
                      {mission_seed("paper"), mission_seed("robust")},
                      kBinary + " run --world empty --mission {}"});
}

TEST(Mutants, Body) {
  expect_no_failures({"body",
                      ".yaml",
                      {read(kSource + "/models/bioloid.yaml")},
                      kBinary + " run --world empty --mission robust --body {}"});
}

TEST(Mutants, Faults) {
  expect_no_failures(
      {"faults",
       ".yaml",
       {read(kSource + "/models/faults-paper.yaml"), read(kSource + "/models/faults-harsh.yaml")},
       kBinary + " run --world empty --mission robust --faults {}"});
}

TEST(Mutants, LinkFaults) {
  expect_no_failures(
      {"link-faults",
       ".yaml",
       {read(kSource + "/models/link-flaky.yaml"), read(kSource + "/models/link-harsh.yaml")},
       kBinary + " run --world empty --mission robust --link inproc --speed 1000 --link-faults {}",
       "[link] no robot opened a session"});
}

TEST(Mutants, RunLog) {
  const auto log = work_dir("seeds") / "u-trap.log";
  ASSERT_EQ(std::system((kBinary + " run --world u-trap --mission robust --seed 3 --log " +
                         log.string() + " >/dev/null")
                            .c_str()),
            0);
  expect_no_failures({"log", ".log", {read(log.string())}, kBinary + " replay {}"});
}

}  // namespace
