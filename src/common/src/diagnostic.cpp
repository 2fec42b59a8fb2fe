#include "pfnav/common/diagnostic.hpp"

#include "pfnav/common/text.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace pfnav {

std::string_view Category::word() const {
  switch (kind_) {
#define PFNAV_CATEGORY_WORD(kind, word, doc) \
  case Kind::kind:                           \
    return word;
    PFNAV_DIAGNOSTIC_CATEGORIES(PFNAV_CATEGORY_WORD)
#undef PFNAV_CATEGORY_WORD
  }
  return {};
}

std::string_view Category::doc() const {
  switch (kind_) {
#define PFNAV_CATEGORY_DOC(kind, word, doc) \
  case Kind::kind:                          \
    return doc;
    PFNAV_DIAGNOSTIC_CATEGORIES(PFNAV_CATEGORY_DOC)
#undef PFNAV_CATEGORY_DOC
  }
  return {};
}

std::vector<Category> all_categories() {
  return {
#define PFNAV_CATEGORY_VALUE(kind, word, doc) Category::Kind::kind,
      PFNAV_DIAGNOSTIC_CATEGORIES(PFNAV_CATEGORY_VALUE)
#undef PFNAV_CATEGORY_VALUE
  };
}

std::string Diagnostic::to_string() const {
  // Whatever a message quotes of a user's bytes, the terminal gets no control sequence.
  constexpr std::size_t kLimit = 4000;
  if (category == Category::Kind::kUsage) {
    std::string out = "pfnav: error: [usage] ";
    if (!file.empty()) out += printable(file, kLimit) + ": ";
    out += printable(message, kLimit, true);
    if (!hint.empty()) out += "\n  hint: " + printable(hint, kLimit, true);
    return out;
  }
  std::string out = file.empty() ? std::string("<input>") : printable(file, kLimit);
  if (position.line > 0) {
    out += ':' + std::to_string(position.line) + ':' + std::to_string(position.column);
  }
  out += ": error: ";
  if (!category.empty()) out += '[' + std::string(category.word()) + "] ";
  out += printable(message, kLimit, true);
  if (!hint.empty()) out += "\n  hint: " + printable(hint, kLimit, true);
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

UsageError::UsageError(std::string subject, std::string message, std::string hint)
    : InputError(Diagnostic{
          std::move(subject), {}, Category::Kind::kUsage, std::move(message), std::move(hint)}) {}

std::string read_text_file(const std::string& path) {
  // A device or a pipe (/dev/zero, /dev/stdin) never ends, or blocks: only regular files.
  std::error_code error;
  const auto status = std::filesystem::status(path, error);
  if (!error && std::filesystem::exists(status) && !std::filesystem::is_regular_file(status))
    throw InputError(Diagnostic{path, {}, "io", "not a regular file", {}});
  constexpr std::uintmax_t kMaxBytes = std::uintmax_t{2} << 30;
  if (!error && std::filesystem::exists(status) &&
      std::filesystem::file_size(path, error) > kMaxBytes)
    throw InputError(Diagnostic{path, {}, "io", "larger than 2 GiB: not a file pfnav reads", {}});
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
