#pragma once
// Text that crosses a trust boundary: read from a file, from the network, or put into a message.

#include <cstddef>
#include <string>
#include <string_view>

namespace pfnav {

// The offset of the first byte that is not part of valid UTF-8 (overlong forms, surrogates and
// code points past U+10FFFF included), or -1 when all of `text` is valid.
std::ptrdiff_t invalid_utf8_at(std::string_view text);

// `text` fit for a message: control bytes and invalid UTF-8 as \xNN, at most `limit` bytes of
// it (then "..."). What a user typed is shown as typed; binary garbage is not echoed raw.
// `keep_newlines`: a message's own line breaks stay.
std::string printable(std::string_view text, std::size_t limit = 80, bool keep_newlines = false);

}  // namespace pfnav
