#pragma once
// One diagnostic format for every file pfnav reads: `file:line:col: error: [category] message`.

#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace pfnav {

struct SourcePosition {
  int line = 0;  // 1-based; 0 = unknown
  int column = 0;
};

struct Diagnostic {
  std::string file;
  SourcePosition position;
  std::string category;  // e.g. "xml", "pnml", "structure"
  std::string message;
  std::string hint;  // optional second line

  // `file:line:col: error: [category] message` (+ `\n  hint: ...`)
  std::string to_string() const;
};

// Bad user data: one or more diagnostics. Exit code 2 at the command line.
class InputError : public std::runtime_error {
 public:
  explicit InputError(std::vector<Diagnostic> diagnostics);
  explicit InputError(Diagnostic diagnostic);
  const std::vector<Diagnostic>& diagnostics() const { return diagnostics_; }

 private:
  std::vector<Diagnostic> diagnostics_;
};

// The whole file as bytes; an InputError "[io] cannot open file" when it cannot be read.
std::string read_text_file(const std::string& path);

// Line/column (1-based, column counts bytes) of a byte offset in `text`.
SourcePosition position_of_offset(std::string_view text, std::ptrdiff_t offset);

}  // namespace pfnav
