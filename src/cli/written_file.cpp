#include "written_file.hpp"

#include <unistd.h>

#include <cstdio>
#include <fstream>

#include "pfnav/common/diagnostic.hpp"

namespace pfnav::cli {

void write_text_file(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out) throw InputError(Diagnostic{path, {}, "io", "cannot write file", {}});
}

void say_written(const std::string& path) {
  if (!path.empty() && isatty(STDERR_FILENO) == 1)
    std::fprintf(stderr, "pfnav: wrote %s\n", path.c_str());
}

}  // namespace pfnav::cli
