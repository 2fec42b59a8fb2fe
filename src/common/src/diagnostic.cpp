#include "pfnav/common/diagnostic.hpp"

#include <algorithm>
#include <fstream>
#include <sstream>

namespace pfnav {

std::string Diagnostic::to_string() const {
  std::string out = file.empty() ? std::string("<input>") : file;
  if (position.line > 0) {
    out += ':' + std::to_string(position.line) + ':' + std::to_string(position.column);
  }
  out += ": error: ";
  if (!category.empty()) out += '[' + category + "] ";
  out += message;
  if (!hint.empty()) out += "\n  hint: " + hint;
  return out;
}

namespace {
std::string join(const std::vector<Diagnostic>& diagnostics) {
  std::string out;
  for (const auto& d : diagnostics) {
    if (!out.empty()) out += '\n';
    out += d.to_string();
  }
  return out;
}
}  // namespace

InputError::InputError(std::vector<Diagnostic> diagnostics)
    : std::runtime_error(join(diagnostics)), diagnostics_(std::move(diagnostics)) {}

InputError::InputError(Diagnostic diagnostic)
    : InputError(std::vector<Diagnostic>{std::move(diagnostic)}) {}

std::string read_text_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(Diagnostic{path, {}, "io", "cannot open file", {}});
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

SourcePosition position_of_offset(std::string_view text, std::ptrdiff_t offset) {
  if (offset < 0) return {};
  const auto end = static_cast<std::size_t>(
      std::min<std::ptrdiff_t>(offset, static_cast<std::ptrdiff_t>(text.size())));
  SourcePosition pos{1, 1};
  for (std::size_t i = 0; i < end; ++i) {
    if (text[i] == '\n') {
      ++pos.line;
      pos.column = 1;
    } else {
      ++pos.column;
    }
  }
  return pos;
}

}  // namespace pfnav
