#include "pfnav/link/link_faults.hpp"

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "pfnav/common/data_path.hpp"
#include "pfnav/common/diagnostic.hpp"
#include "pfnav/yaml/document.hpp"

namespace pfnav::link {

bool LinkFaults::any() const {
  return good_loss > 0 || (bad_loss > 0 && p_enter_bad > 0) || bit_error_rate > 0 ||
         duplicate > 0 || reorder > 0 || delay_ms > 0 || jitter_ms > 0 ||
         (outage_every_s > 0 && outage_s > 0) || byte_drop > 0;
}

double LinkFaults::mean_loss() const {
  const double to_bad = p_enter_bad, to_good = p_leave_bad;
  if (to_bad + to_good <= 0) return good_loss;
  const double share_bad = to_bad / (to_bad + to_good);
  return (1 - share_bad) * good_loss + share_bad * bad_loss;
}

namespace {

constexpr double kHoldBackMs = 30;

SourcePosition mark(const YAML::Node& n) {
  return {static_cast<int>(n.Mark().line) + 1, static_cast<int>(n.Mark().column) + 1};
}

}  // namespace

LinkFaults parse_link_faults(const std::string& text, const std::string& file) {
  const auto fail = [&](const YAML::Node& n, const std::string& why) {
    throw InputError(Diagnostic{file, mark(n), "link faults", why, {}});
  };
  const YAML::Node root = yaml::load(text, file, "link faults");
  if (!root.IsMap()) fail(root, "a link fault profile is a mapping of settings");
  LinkFaults f;
  const auto number = [&](const YAML::Node& v, const std::string& key, double lo, double hi) {
    double x = 0;
    try {
      x = v.as<double>();
    } catch (const YAML::Exception&) {
      fail(v, "'" + key + "' is a number");
    }
    if (!(x >= lo && x <= hi))
      fail(v, "'" + key + "' is " + v.as<std::string>() + ", outside [" + std::to_string(lo) +
                  ", " + std::to_string(hi) + "]");
    return x;
  };
  // Every setting: its key (a dotted one sits in a mapping), where it goes, its range.
  struct Setting {
    const char* key;
    double* field;
    double lo, hi;
  };
  const Setting settings[] = {{"loss.good", &f.good_loss, 0, 1},
                              {"loss.bad", &f.bad_loss, 0, 1},
                              {"loss.enter_bad", &f.p_enter_bad, 0, 1},
                              {"loss.leave_bad", &f.p_leave_bad, 0, 1},
                              {"bit_error_rate", &f.bit_error_rate, 0, 0.01},
                              {"duplicate", &f.duplicate, 0, 1},
                              {"reorder", &f.reorder, 0, 1},
                              {"delay_ms", &f.delay_ms, 0, 10000},
                              {"jitter_ms", &f.jitter_ms, 0, 10000},
                              {"outage.every_s", &f.outage_every_s, 0, 1e6},
                              {"outage.duration_s", &f.outage_s, 0, 600},
                              {"byte_drop", &f.byte_drop, 0, 1}};
  const auto set = [&](const YAML::Node& key_node, const std::string& key, const YAML::Node& v) {
    for (const auto& s : settings) {
      if (key == s.key) {
        *s.field = number(v, key, s.lo, s.hi);
        return;
      }
    }
    std::string known = "name";
    for (const auto& s : settings) known += std::string(", ") + s.key;
    fail(key_node, "unknown key '" + key + "' (expected " + known + ")");
  };
  try {
    for (const auto& kv : root) {
      const auto key = kv.first.as<std::string>();
      if (key == "name") {
        if (!kv.second.IsScalar()) fail(kv.second, "'name' is a text");
        f.name = kv.second.as<std::string>();
      } else if (key == "loss" || key == "outage") {
        if (!kv.second.IsMap()) fail(kv.second, "'" + key + "' is a mapping of settings");
        for (const auto& sub : kv.second)
          set(sub.first, key + "." + sub.first.as<std::string>(), sub.second);
      } else {
        set(kv.first, key, kv.second);
      }
    }
  } catch (const YAML::Exception& e) {  // a key that is not a text, and the like
    throw InputError(
        Diagnostic{file, {e.mark.line + 1, e.mark.column + 1}, "link faults", e.msg, {}});
  }
  return f;
}

LinkFaults read_link_faults(const std::string& name_or_path) {
  if (name_or_path == "none") return {};
  const auto path = resolve_named_file(
      name_or_path, {"models", "link-", "link faults", "link fault profile", "none, flaky, harsh"});
  // read_text_file refuses devices and pipes.
  return parse_link_faults(read_text_file(path), path);
}

FaultyTransport::FaultyTransport(std::unique_ptr<Transport> inner, LinkFaults faults,
                                 std::uint64_t seed, double speed)
    : inner_(std::move(inner)), f_(std::move(faults)), speed_(std::max(speed, 1e-3)), rng_(seed) {
  const auto now = Clock::now();
  next_outage_ = now + std::chrono::hours(24 * 365);
  if (f_.outage_every_s > 0 && f_.outage_s > 0)
    next_outage_ = now + wall(std::exponential_distribution<double>(1 / f_.outage_every_s)(rng_));
}

FaultyTransport::Clock::duration FaultyTransport::wall(double robot_seconds) const {
  return std::chrono::duration_cast<Clock::duration>(
      std::chrono::duration<double>(robot_seconds / speed_));
}

bool FaultyTransport::chance(double p) {
  return p > 0 && std::uniform_real_distribution<double>(0, 1)(rng_) < p;
}

bool FaultyTransport::in_outage(Clock::time_point now) {
  if (now < outage_end_) return true;
  if (now < next_outage_) return false;
  ++stats_.outages;
  outage_end_ = now + wall(f_.outage_s);
  next_outage_ =
      outage_end_ + wall(std::exponential_distribution<double>(1 / f_.outage_every_s)(rng_));
  return true;
}

void FaultyTransport::schedule(std::vector<std::uint8_t> bytes, Clock::time_point now,
                               double extra_ms) {
  double delay = f_.delay_ms + extra_ms;
  if (f_.jitter_ms > 0) delay += std::uniform_real_distribution<double>(0, f_.jitter_ms)(rng_);
  const auto due = now + wall(delay / 1000);
  // Jitter may reorder frames, as a radio with retries does; insert by due time.
  auto at = pending_.end();
  while (at != pending_.begin() && std::prev(at)->due > due) --at;
  pending_.insert(at, Pending{due, std::move(bytes)});
}

void FaultyTransport::flush(Clock::time_point now) {
  while (!pending_.empty() && pending_.front().due <= now) {
    inner_->send(pending_.front().bytes);
    pending_.pop_front();
  }
}

void FaultyTransport::send(std::span<const std::uint8_t> bytes) {
  const auto now = Clock::now();
  flush(now);
  ++stats_.frames;
  if (in_outage(now)) {
    ++stats_.outage_losses;
    return;
  }
  bad_ = bad_ ? !chance(f_.p_leave_bad) : chance(f_.p_enter_bad);
  if (chance(bad_ ? f_.bad_loss : f_.good_loss)) {
    ++stats_.lost;
    return;
  }
  std::vector<std::uint8_t> out;
  out.reserve(bytes.size());
  for (const auto b : bytes) {
    if (chance(f_.byte_drop)) {
      ++stats_.bytes_dropped;
      continue;
    }
    out.push_back(b);
  }
  if (f_.bit_error_rate > 0) {
    bool flipped = false;
    for (auto& b : out)
      for (int bit = 0; bit < 8; ++bit)
        if (chance(f_.bit_error_rate)) {
          b = static_cast<std::uint8_t>(b ^ (1u << bit));
          flipped = true;
        }
    if (flipped) ++stats_.corrupted;
  }
  const int copies = chance(f_.duplicate) ? 2 : 1;
  if (copies == 2) ++stats_.duplicated;
  // A reordered frame is held back long enough for the next ones to overtake it.
  const bool late = chance(f_.reorder);
  if (late) ++stats_.reordered;
  for (int c = 0; c < copies; ++c) schedule(out, now, late ? kHoldBackMs : 0.0);
  flush(now);
}

std::size_t FaultyTransport::receive(std::span<std::uint8_t> buffer,
                                     std::chrono::milliseconds timeout) {
  const auto deadline = Clock::now() + timeout;
  for (;;) {
    const auto now = Clock::now();
    flush(now);
    if (now >= deadline && timeout.count() > 0) return 0;
    auto wait = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - now);
    if (!pending_.empty())
      wait =
          std::min(wait, std::chrono::ceil<std::chrono::milliseconds>(pending_.front().due - now));
    const auto n = inner_->receive(buffer, std::max(wait, std::chrono::milliseconds(0)));
    if (n > 0 || timeout.count() == 0) return n;
  }
}

std::string FaultyTransport::describe() const {
  return inner_->describe() + " with link faults '" + f_.name + "'";
}

}  // namespace pfnav::link
