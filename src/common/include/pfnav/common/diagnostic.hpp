#pragma once
// One diagnostic format for every file pfnav reads: `file:line:col: error: [category] message`.

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace pfnav {

struct SourcePosition {
  int line = 0;  // 1-based; 0 = unknown
  int column = 0;
};

// Every kind of diagnostic pfnav gives, in one closed list: the word between the brackets of
// `file:line:col: error: [word] message` (scripts match on it, so a word is never renamed).
#define PFNAV_DIAGNOSTIC_CATEGORIES(X)                                                   \
  X(kNone, "", "no category")                                                            \
  X(kUsage, "usage", "a command-line option or an id given on it")                       \
  X(kIo, "io", "a file that cannot be read or written")                                  \
  X(kXml, "xml", "XML that is not well formed")                                          \
  X(kPnml, "pnml", "a PNML net")                                                         \
  X(kQuery, "query", "a query (text syntax or the contest's XML)")                       \
  X(kFiring, "firing", "a firing sequence")                                              \
  X(kFaultSpec, "faults spec", "a fault spec for pfnav net add-faults")                  \
  X(kFll, "fll", "a fuzzylite FLL model")                                                \
  X(kFis, "fis", "a MATLAB FIS model or a FIS in general")                               \
  X(kFcl, "fcl", "an IEC 61131-7 FCL model")                                             \
  X(kFld, "fld", "a fuzzylite FLD data file")                                            \
  X(kWorld, "world", "a world file")                                                     \
  X(kMap, "map", "a ROS map (YAML and image)")                                           \
  X(kBody, "body", "a body file")                                                        \
  X(kFaults, "faults", "a fault profile of the simulator (or a fault injected by hand)") \
  X(kLinkFaults, "link faults", "a link fault profile")                                  \
  X(kMission, "mission", "a mission file")                                               \
  X(kGuard, "guard", "a guard expression")                                               \
  X(kVerify, "verify", "a mission's verify: properties")                                 \
  X(kIr, "ir", "an IR calibration table")                                                \
  X(kCalibrate, "calibrate", "camera calibration samples")                               \
  X(kNavigator, "navigator", "navigation settings")                                      \
  X(kBatch, "batch", "a batch's files (out, shards, resume)")                            \
  X(kReplay, "replay", "a run log")                                                      \
  X(kLink, "link", "a link URI or transport")                                            \
  X(kKey, "key", "a link key file")                                                      \
  X(kMonitor, "monitor", "the monitor's settings")

class Category {
 public:
  enum class Kind : std::uint8_t {
#define PFNAV_CATEGORY_KIND(kind, word, doc) kind,
    PFNAV_DIAGNOSTIC_CATEGORIES(PFNAV_CATEGORY_KIND)
#undef PFNAV_CATEGORY_KIND
  };
  constexpr Category(Kind kind = Kind::kNone) : kind_(kind) {}  // NOLINT: implicit by design
  // From its word, checked when compiled: `Diagnostic{file, at, "mission", ...}` compiles only
  // for a word of the list.
  consteval Category(const char* word) : kind_(lookup(word)) {}  // NOLINT: implicit by design
  constexpr Kind kind() const {
    return kind_;
  }
  std::string_view word() const;
  std::string_view doc() const;
  bool empty() const {
    return kind_ == Kind::kNone;
  }
  friend constexpr bool operator==(Category, Category) = default;

 private:
  static consteval bool same(const char* a, const char* b) {
    while (*a && *a == *b) ++a, ++b;
    return *a == *b;
  }
  static consteval Kind lookup(const char* word) {
#define PFNAV_CATEGORY_LOOKUP(kind, name, doc) \
  if (same(word, name)) return Kind::kind;
    PFNAV_DIAGNOSTIC_CATEGORIES(PFNAV_CATEGORY_LOOKUP)
#undef PFNAV_CATEGORY_LOOKUP
    throw "not a diagnostic category (add it to PFNAV_DIAGNOSTIC_CATEGORIES)";
  }
  Kind kind_;
};

// Every category, in the list's order.
std::vector<Category> all_categories();

struct Diagnostic {
  std::string file;  // for a usage error: the option or id it is about
  SourcePosition position;
  Category category;
  std::string message;
  std::string hint;  // optional second line

  // `file:line:col: error: [category] message` (+ `\n  hint: ...`); a usage error reads
  // `pfnav: error: [usage] --shard: message`.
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

// A mistake on the command line: an option's value, or an id given there (`T99`), not a file.
class UsageError : public InputError {
 public:
  UsageError(std::string subject, std::string message, std::string hint = {});
};

// The whole file as bytes; an InputError "[io] cannot open file" when it cannot be read.
std::string read_text_file(const std::string& path);

// Line/column (1-based, column counts bytes) of a byte offset in `text`.
SourcePosition position_of_offset(std::string_view text, std::ptrdiff_t offset);

}  // namespace pfnav
