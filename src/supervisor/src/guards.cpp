#include "pfnav/supervisor/guards.hpp"

#include <muParser.h>

#include <cmath>

namespace pfnav::supervisor {

std::string known_variables() {
  std::string out;
  for (const char* n : kVarNames) out += (out.empty() ? "" : ", ") + std::string(n);
  return out;
}

struct Guard::Parser {
  mu::Parser parser;
};

namespace {
double not_fn(double v) {
  return v == 0.0 ? 1.0 : 0.0;
}
}  // namespace

Guard::Guard(const std::string& expression, Variables& vars, const std::string& file,
             SourcePosition at, const std::vector<std::string>& user_names)
    : parser_(std::make_unique<Parser>()), text_(expression) {
  const auto fail = [&](const std::string& message) {
    throw InputError(Diagnostic{file, at, "mission", message, {}});
  };
  auto& p = parser_->parser;
  try {
    p.DefineFun("not", not_fn);
    p.DefineInfixOprt("!", not_fn);
    for (std::size_t i = 0; i < kVarNames.size(); ++i) p.DefineVar(kVarNames[i], &vars.value[i]);
    for (std::size_t i = 0; i < user_names.size() && i < Variables::kUserSlots; ++i)
      p.DefineVar(user_names[i], &vars[UserVariable{i}]);
    p.SetExpr(expression);
    p.Eval();  // parses now, so that errors surface at load time
  } catch (const mu::Parser::exception_type& e) {
    const std::string& token = e.GetToken();
    if (e.GetCode() == mu::ecUNASSIGNABLE_TOKEN && !token.empty()) {
      std::string known = known_variables();
      for (const auto& n : user_names) known += ", " + n;
      fail("guard '" + expression + "': unknown name '" + token + "' (known: " + known + ")");
    }
    fail("guard '" + expression + "': " + e.GetMsg());
  }
}

Guard::~Guard() = default;
Guard::Guard(Guard&&) noexcept = default;
Guard& Guard::operator=(Guard&&) noexcept = default;

bool Guard::holds() const {
  const double v = parser_->parser.Eval();
  return v != 0.0 && !std::isnan(v);
}

}  // namespace pfnav::supervisor
