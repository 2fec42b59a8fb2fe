#pragma once
// The files commands write: written whole (an InputError naming the file when it cannot be),
// and said where for the person at the terminal. A script's stderr stays quiet (the navigation
// benchmark writes thousands of worlds); `fis plot` and `net add-faults` say it on stdout.

#include <string>

namespace pfnav::cli {

void write_text_file(const std::string& path, const std::string& text);
// "pfnav: wrote PATH" on stderr when stderr is a terminal.
void say_written(const std::string& path);

}  // namespace pfnav::cli
