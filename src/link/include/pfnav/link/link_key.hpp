#pragma once
// The authenticated mode's pre-shared key (docs/protocol.md, "Authenticated mode"): a file of
// 32 hexadecimal digits (128 bits), readable by its owner only, like an SSH private key.

#include <string>

#include "pfnav/link/wire.hpp"

namespace pfnav::link {

// InputError naming the file (and line:col of a bad digit) when it is not such a key, or when
// group or others may read it.
LinkKey read_link_key(const std::string& path);

}  // namespace pfnav::link
