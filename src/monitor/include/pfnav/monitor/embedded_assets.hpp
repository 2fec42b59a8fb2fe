#pragma once
// The built dashboard (web/dist) compiled into the binary, so that `pfnav serve` needs no files
// beside it; generated at build time by cmake/embed_assets.cmake (empty when the dashboard was
// not built).

#include <cstddef>
#include <span>

namespace pfnav::monitor {

struct EmbeddedAsset {
  const char* path;  // "/index.html", "/assets/index-....js"
  const char* mime;
  const unsigned char* data;
  std::size_t size;
};

std::span<const EmbeddedAsset> embedded_assets();

}  // namespace pfnav::monitor
