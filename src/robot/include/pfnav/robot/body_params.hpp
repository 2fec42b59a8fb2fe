#pragma once
// The simulated humanoid's parameters (robot_api/body_spec.hpp), from a YAML body file
// (models/bioloid.yaml; every value and where it comes from in docs/robot.md).
// models/bioloid-ideal.yaml is the same body without noise, for tests.

#include <string>

#include "pfnav/robot_api/body_spec.hpp"

namespace pfnav::robot {

// Throws InputError naming the file, line and field.
BodyParams read_body_file(const std::string& path);
BodyParams read_body(const std::string& yaml_text, const std::string& file);
// A shipped body by name (models/NAME.yaml) or a path.
std::string resolve_body(const std::string& name_or_path);

}  // namespace pfnav::robot
