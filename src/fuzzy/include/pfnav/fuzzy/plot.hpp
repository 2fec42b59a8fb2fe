#pragma once
// An SVG picture of a FIS: the membership functions of every variable (singletons as spikes)
// and, for rule blocks over two or three inputs written as one term per input, the rule table.

#include <string>

#include "pfnav/fuzzy/engine.hpp"

namespace pfnav::fuzzy {

std::string plot_svg(const Engine& engine);

}  // namespace pfnav::fuzzy
