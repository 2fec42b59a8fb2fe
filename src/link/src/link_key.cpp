#include "pfnav/link/link_key.hpp"

#include <sys/stat.h>

#include <cctype>

#include "pfnav/common/diagnostic.hpp"

namespace pfnav::link {

LinkKey read_link_key(const std::string& path) {
  const auto fail = [&](SourcePosition at, const std::string& message, std::string hint = {}) {
    return InputError(Diagnostic{path, at, "key", message, std::move(hint)});
  };
  struct stat info {};
  if (::stat(path.c_str(), &info) != 0) throw fail({}, "cannot open file");
  if (!S_ISREG(info.st_mode)) throw fail({}, "not a regular file");
  if ((info.st_mode & (S_IRWXG | S_IRWXO)) != 0)
    throw fail({}, "the key may be read by others", "chmod 600 " + path);
  if (info.st_size > 4096) throw fail({}, "too long for a key (32 hexadecimal digits)");
  const std::string text = read_text_file(path);
  LinkKey key{};
  std::size_t digits = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (std::isspace(c)) continue;
    const auto at = position_of_offset(text, static_cast<std::ptrdiff_t>(i));
    if (!std::isxdigit(c)) throw fail(at, "a key is 32 hexadecimal digits; this is not one");
    if (digits == 2 * key.size()) throw fail(at, "more than 32 hexadecimal digits");
    const int value = std::isdigit(c) ? c - '0' : std::tolower(c) - 'a' + 10;
    key[digits / 2] = static_cast<std::uint8_t>(key[digits / 2] | value << (digits % 2 ? 0 : 4));
    ++digits;
  }
  if (digits != 2 * key.size())
    throw fail({}, "a key is 32 hexadecimal digits, this file has " + std::to_string(digits),
               "make one with: head -c 16 /dev/urandom | od -An -tx1 | tr -d ' \\n' > " + path);
  return key;
}

}  // namespace pfnav::link
