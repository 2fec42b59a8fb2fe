#pragma once
// The transports' factories, for open_transport.
#include "pfnav/common/diagnostic.hpp"
#include "pfnav/link/transport.hpp"

namespace pfnav::link {
std::unique_ptr<Transport> open_udp(const Uri& u, Role role);
std::unique_ptr<Transport> open_serial(const Uri& u);
}  // namespace pfnav::link
