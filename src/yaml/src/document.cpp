#include "pfnav/yaml/document.hpp"

#include <yaml-cpp/eventhandler.h>

#include <filesystem>
#include <sstream>
#include <unordered_map>
#include <vector>

#include "pfnav/common/diagnostic.hpp"
#include "pfnav/common/text.hpp"

namespace pfnav::yaml {

namespace {

SourcePosition at(const YAML::Mark& m) {
  return {m.line >= 0 ? m.line + 1 : 0, m.column >= 0 ? m.column + 1 : 0};
}

// yaml-cpp's events, checked as they come: no aliases, a node budget, no key twice.
class Checker final : public YAML::EventHandler {
 public:
  Checker(const std::string& file, Category category, std::size_t max_nodes)
      : file_(file), category_(category), max_nodes_(max_nodes) {}

  void OnDocumentStart(const YAML::Mark&) override {}
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t) override { node(mark, nullptr); }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override {
    fail(mark, "aliases (*name) are not accepted: write the value out");
  }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                const std::string& value) override {
    node(mark, &value);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {
    node(mark, nullptr);
    open_.push_back({});
  }
  void OnSequenceEnd() override { open_.pop_back(); }
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {
    node(mark, nullptr);
    open_.push_back({true, true, {}});
  }
  void OnMapEnd() override { open_.pop_back(); }

 private:
  struct Collection {
    bool map = false, next_is_key = false;
    std::unordered_map<std::string, int> keys;  // key → its line
  };

  // Every node: counted; a scalar key checked against its mapping's others.
  void node(const YAML::Mark& mark, const std::string* scalar) {
    if (++nodes_ > max_nodes_)
      fail(mark, "more than " + std::to_string(max_nodes_) + " nodes: not a file pfnav reads");
    if (open_.empty() || !open_.back().map) return;
    auto& m = open_.back();
    if (m.next_is_key && scalar) {
      const auto [it, fresh] = m.keys.emplace(*scalar, mark.line + 1);
      if (!fresh)
        fail(mark, "key '" + printable(*scalar) + "' appears twice (first on line " +
                       std::to_string(it->second) + ")");
    }
    m.next_is_key = !m.next_is_key;
  }

  [[noreturn]] void fail(const YAML::Mark& mark, const std::string& message) const {
    throw InputError(Diagnostic{file_, at(mark), category_, message, {}});
  }

  const std::string& file_;
  Category category_;
  std::size_t max_nodes_, nodes_ = 0;
  std::vector<Collection> open_;
};

}  // namespace

YAML::Node load(std::string_view text, const std::string& file, Category category, Limits limits) {
  const auto fail = [&](SourcePosition where, const std::string& message) {
    return InputError(Diagnostic{file, where, category, message, {}});
  };
  if (text.size() > limits.max_bytes)
    throw fail({}, "larger than " + std::to_string(limits.max_bytes >> 20) +
                       " MiB: not a file pfnav reads");
  if (const auto bad = invalid_utf8_at(text); bad >= 0) {
    auto where = position_of_offset(text, bad);
    throw fail(where, "not UTF-8 text (byte " + std::to_string(bad + 1) + ")");
  }
  const std::string copy(text);
  try {
    {
      std::istringstream events(copy);
      YAML::Parser parser(events);
      Checker checker(file, category, limits.max_nodes);
      parser.HandleNextDocument(checker);
    }
    auto root = YAML::Load(copy);
    if (!root || root.IsNull())
      throw fail({1, 1}, "the file has no YAML content (a " + std::string(category.word()) +
                             " file is a mapping)");
    return root;
  } catch (const YAML::Exception& e) {  // syntax, and yaml-cpp's nesting limit
    throw fail(at(e.mark), e.msg);
  }
}

YAML::Node load_file(const std::string& path, Category category, Limits limits) {
  std::error_code error;
  const auto status = std::filesystem::status(path, error);
  if (error || !std::filesystem::exists(status))
    throw InputError(Diagnostic{path, {}, "io", "cannot open file", {}});
  if (!std::filesystem::is_regular_file(status))
    throw InputError(Diagnostic{path, {}, category, "not a regular file", {}});
  if (std::filesystem::file_size(path, error) > limits.max_bytes)
    throw InputError(Diagnostic{
        path,
        {},
        category,
        "larger than " + std::to_string(limits.max_bytes >> 20) + " MiB: not a file pfnav reads",
        {}});
  return load(read_text_file(path), path, category, limits);
}

}  // namespace pfnav::yaml
