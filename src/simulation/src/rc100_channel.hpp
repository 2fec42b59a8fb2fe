#pragma once
// The stock Robotis link the paper used (RC-100 packets over Zigbee, docs/protocol.md), between
// the supervisor and the simulated body, in the robot's simulated time: a run stays as fast
// and as reproducible (by its seed) as one without a link. It does what Rc100Robot and
// Rc100Emulator (src/link) do over a real transport: a command is one packet, sent once; its
// answer is one status packet; when either is lost the PC waits for it as long as the motion
// should take (robot::status_wait_s, at most the status timeout) and takes the motion as
// refused (a lost status: it ran all the same); a refusal it receives says the robot is down;
// a pan (robot::repeatable) is sent again, up to three times, and the PC takes the camera to
// point where the last status it got says; a walk's length is the
// nominal one (the Task program cannot measure it); sensors come as packets of their own, and
// during an outage the PC keeps the last values it got. Packets are lost in outages (a link
// lost for seconds, beginning at random) and, outside them, each with a fixed probability.

#include <cstdint>
#include <optional>
#include <random>

#include "pfnav/robot/body.hpp"
#include "pfnav/simulation/simulation.hpp"
#include "pfnav/supervisor/robot_port.hpp"

namespace pfnav::supervisor {

class Rc100Channel final : public RobotPort {
 public:
  Rc100Channel(robot::Body& body, const SimulatedLink& link, std::uint64_t seed);
  robot::Outcome execute(const robot::Command& c) override;
  robot::SensorFrame sense() override;
  double time_s() const override { return body_.time_s(); }
  bool link_ok() const override;
  std::vector<std::pair<std::string, double>> link_statistics() const override;

 private:
  bool lost();  // the fate of a packet sent now
  // One send of `c` and the wait for its status: nothing when either packet was lost.
  std::optional<robot::Outcome> send_once(const robot::Command& c);
  bool in_outage();

  robot::Body& body_;
  SimulatedLink link_;
  std::mt19937_64 rng_;
  double next_outage_s_ = 0, outage_end_s_ = -1, last_rx_s_ = -1;
  robot::SensorFrame last_;  // what the PC holds of each sensor channel
  bool have_frame_ = false, fallen_ = false;
  double pan_deg_ = 0;
  std::uint64_t packets_ = 0, lost_ = 0, outages_ = 0, commands_lost_ = 0, statuses_lost_ = 0;
};

}  // namespace pfnav::supervisor
