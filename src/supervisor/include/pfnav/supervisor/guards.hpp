#pragma once
// A transition's guard: an expression over the mission variables (muparser: arithmetic,
// comparisons, && || !, functions such as abs), true when non-zero. Compiled once; evaluating
// allocates nothing.

#include <memory>
#include <string>
#include <vector>

#include "pfnav/common/diagnostic.hpp"
#include "pfnav/supervisor/variables.hpp"

namespace pfnav::supervisor {

class Guard {
 public:
  // Throws InputError at `at` in `file` for a syntax error or an unknown name (naming it and
  // listing the known ones). `user_names`: the program's own variables, in slot order
  // (ActivityRegistry::variable_names()).
  Guard(const std::string& expression, Variables& vars, const std::string& file, SourcePosition at,
        const std::vector<std::string>& user_names = {});
  ~Guard();
  Guard(Guard&&) noexcept;
  Guard& operator=(Guard&&) noexcept;

  bool holds() const;
  const std::string& text() const { return text_; }

 private:
  struct Parser;
  std::unique_ptr<Parser> parser_;
  std::string text_;
};

}  // namespace pfnav::supervisor
