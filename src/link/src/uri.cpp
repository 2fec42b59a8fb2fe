#include <charconv>

#include "pfnav/common/diagnostic.hpp"
#include "pfnav/link/transport.hpp"

namespace pfnav::link {

namespace {

[[noreturn]] void bad(const std::string& uri, const std::string& why) {
  throw InputError(Diagnostic{uri,
                              {},
                              "link",
                              why + " (expected udp://HOST:PORT, "
                                    "serial:///dev/DEVICE?baud=N or inproc)",
                              {}});
}

int number(const std::string& uri, const std::string& text, const char* what, int lo, int hi) {
  int v = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc{} || end != text.data() + text.size() || v < lo || v > hi)
    bad(uri, std::string("bad ") + what + " '" + text + "'");
  return v;
}

}  // namespace

Uri parse_uri(const std::string& uri) {
  Uri u;
  if (uri == "inproc" || uri == "inproc://") {
    u.scheme = "inproc";
    return u;
  }
  const auto colon = uri.find("://");
  if (colon == std::string::npos) bad(uri, "no scheme");
  u.scheme = uri.substr(0, colon);
  const std::string rest = uri.substr(colon + 3);
  if (u.scheme == "udp") {
    const auto sep = rest.rfind(':');
    if (sep == std::string::npos || sep == 0) bad(uri, "no host:port");
    u.host = rest.substr(0, sep);
    u.port = number(uri, rest.substr(sep + 1), "port", 1, 65535);
    return u;
  }
  if (u.scheme == "serial") {
    const auto q = rest.find('?');
    u.path = rest.substr(0, q);
    if (u.path.empty() || u.path[0] != '/') bad(uri, "no device path");
    if (q != std::string::npos) {
      const std::string query = rest.substr(q + 1);
      if (query.rfind("baud=", 0) != 0) bad(uri, "unknown option '" + query + "'");
      u.baud = number(uri, query.substr(5), "baud rate", 1200, 4000000);
    }
    return u;
  }
  bad(uri, "unknown scheme '" + u.scheme + "'");
}

}  // namespace pfnav::link
