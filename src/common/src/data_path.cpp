#include "pfnav/common/data_path.hpp"

#include <cstdlib>
#include <system_error>

#include "pfnav/common/diagnostic.hpp"

namespace pfnav {

namespace {

namespace fs = std::filesystem;

bool is_data_root(const fs::path& p) {
  std::error_code ec;
  return fs::is_directory(p / "models", ec);
}

// The folder of the running program (Linux: /proc/self/exe); empty when it cannot be read.
fs::path program_folder() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::path() : exe.parent_path();
}

}  // namespace

std::vector<fs::path> data_roots() {
  std::vector<fs::path> roots;
  if (const char* env = std::getenv("PFNAV_DATA_DIR"); env != nullptr && *env != '\0')
    roots.emplace_back(env);
  for (fs::path dir = program_folder(); !dir.empty(); dir = dir.parent_path()) {
    if (is_data_root(dir / "share" / "pfnav")) {
      roots.push_back(dir / "share" / "pfnav");
      break;
    }
    if (dir == dir.root_path()) break;
  }
  roots.emplace_back(PFNAV_INSTALL_DATADIR);
  return roots;
}

fs::path find_data_file(std::string_view relative) {
  for (const auto& root : data_roots()) {
    std::error_code ec;
    auto candidate = root / relative;
    if (fs::is_regular_file(candidate, ec)) return candidate;
  }
  return {};
}

std::string data_roots_text() {
  std::string text;
  for (const auto& root : data_roots()) text += (text.empty() ? "" : ", ") + root.string();
  return text;
}

std::string resolve_named_file(const std::string& name_or_path, const NamedFileKind& kind) {
  std::error_code ec;
  if (fs::exists(name_or_path, ec)) return name_or_path;
  // A name, not a path: nothing that climbs out of the data folder.
  const bool plain = !name_or_path.empty() && name_or_path.find('/') == std::string::npos &&
                     name_or_path != "." && name_or_path != "..";
  if (plain) {
    const auto found = find_data_file(std::string(kind.folder) + "/" + std::string(kind.prefix) +
                                      name_or_path + ".yaml");
    if (!found.empty()) return found.string();
  }
  throw InputError(Diagnostic{
      name_or_path,
      {},
      kind.category,
      "no such file, and no shipped " + std::string(kind.what) + " of that name (" +
          std::string(kind.known) + ")",
      "shipped data is looked for in " + data_roots_text() + " (set PFNAV_DATA_DIR to choose)"});
}

}  // namespace pfnav
