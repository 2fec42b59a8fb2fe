#pragma once
// The activities pfnav ships (the paper's Table 1 and the robust net's), registered by name in
// shipped_activities() (activity_registry.hpp); docs/supervisor.md and `pfnav mission
// activities` list them with their parameters.

#include "pfnav/supervisor/activity.hpp"
#include "pfnav/supervisor/activity_registry.hpp"
