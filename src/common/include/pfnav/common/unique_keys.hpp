#pragma once
// Repeated keys in a user's YAML file. YAML forbids them, but the parser keeps both and a reader
// sees whichever it looks up first: a mission with `fis:` twice silently ran with one of them.
// A template over the YAML node type, so that this module still depends on nothing.

#include <string>
#include <utility>
#include <vector>

#include "pfnav/common/diagnostic.hpp"

namespace pfnav {

// Throws an InputError at the second occurrence of any key repeated in a mapping of `node`, at
// any depth: `file:line:col: error: [category] key 'k' appears twice (first on line n)`.
template <class Node>
void reject_duplicate_keys(const Node& node, const std::string& file, const std::string& category) {
  if (node.IsMap()) {
    std::vector<std::pair<std::string, int>> seen;  // key, line (mappings are small)
    for (const auto& kv : node) {
      if (kv.first.IsScalar()) {
        const std::string key = kv.first.Scalar();
        const auto mark = kv.first.Mark();
        for (const auto& [k, line] : seen)
          if (k == key)
            throw InputError(Diagnostic{
                file,
                {mark.line + 1, mark.column + 1},
                category,
                "key '" + key + "' appears twice (first on line " + std::to_string(line) + ")",
                {}});
        seen.emplace_back(key, mark.line + 1);
      }
      reject_duplicate_keys(kv.second, file, category);
    }
  } else if (node.IsSequence()) {
    for (const auto& item : node) reject_duplicate_keys(item, file, category);
  }
}

}  // namespace pfnav
