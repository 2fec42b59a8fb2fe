#pragma once
// A user's YAML file, checked before it is built (src/yaml/README.md).

#include <yaml-cpp/yaml.h>

#include "pfnav/common/diagnostic.hpp"

#include <cstddef>
#include <string>
#include <string_view>

namespace pfnav::yaml {

struct Limits {
  std::size_t max_bytes = 8u << 20;
  std::size_t max_nodes = 1'000'000;
};

// The first document of `text` (the contents of `file`). InputError
// `file:line:col: error: [category] ...` for a syntax error, invalid UTF-8, an alias, a key
// twice in a mapping, or a file past the limits.
YAML::Node load(std::string_view text, const std::string& file, Category category,
                Limits limits = {});

// The same for a file on disk, refused by its size before it is read (and never a device).
YAML::Node load_file(const std::string& path, Category category, Limits limits = {});

}  // namespace pfnav::yaml
