#include "occupancy_map.hpp"

#include <yaml-cpp/yaml.h>

#include <cctype>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "pfnav/yaml/document.hpp"

namespace pfnav::world {

namespace {

[[noreturn]] void fail(const std::string& file, int line, const std::string& message) {
  throw InputError(Diagnostic{file, {line, line > 0 ? 1 : 0}, "map", message, {}});
}

struct Image {
  int width = 0, height = 0, max = 255;
  std::vector<int> pixels;  // row-major, row 0 at the top
};

// Binary (P5) or plain (P2) PGM.
Image read_pgm(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path, 0, "cannot read the map image");
  std::string magic;
  in >> magic;
  if (magic != "P5" && magic != "P2") fail(path, 1, "not a PGM image (P5 or P2)");
  const auto next_int = [&](const char* what) {
    for (;;) {
      in >> std::ws;
      if (in.peek() == '#') {
        std::string comment;
        std::getline(in, comment);
        continue;
      }
      int v = 0;
      if (!(in >> v) || v <= 0) fail(path, 0, std::string("bad PGM header: ") + what);
      return v;
    }
  };
  Image img;
  img.width = next_int("width");
  img.height = next_int("height");
  img.max = next_int("maximum value");
  if (img.max > 65535) fail(path, 0, "bad PGM header: maximum value");
  if (static_cast<long long>(img.width) * img.height > 64LL * 1024 * 1024)
    fail(path, 0, "the map image is too large");
  img.pixels.resize(static_cast<std::size_t>(img.width) * img.height);
  if (magic == "P2") {
    for (auto& p : img.pixels) {
      if (!(in >> p)) fail(path, 0, "the image has fewer pixels than its header says");
    }
    return img;
  }
  in.get();  // the single whitespace after the header
  const int bytes = img.max < 256 ? 1 : 2;
  std::vector<unsigned char> raw(img.pixels.size() * bytes);
  in.read(reinterpret_cast<char*>(raw.data()), static_cast<std::streamsize>(raw.size()));
  if (in.gcount() != static_cast<std::streamsize>(raw.size()))
    fail(path, 0, "the image has fewer pixels than its header says");
  for (std::size_t i = 0; i < img.pixels.size(); ++i)
    img.pixels[i] = bytes == 1 ? raw[i] : (raw[2 * i] << 8) | raw[2 * i + 1];
  return img;
}

}  // namespace

OccupancyMap read_occupancy_map(const std::string& yaml_path) {
  const YAML::Node doc = yaml::load_file(yaml_path, "map");
  const YAML::Node& map = doc;
  for (const char* key : {"image", "resolution", "origin"}) {
    if (!map[key]) fail(yaml_path, 1, std::string("missing '") + key + "'");
  }
  double resolution = 0, occupied = 0.65, yaw = 0, ox = 0, oy = 0;
  bool negate = false;
  try {
    resolution = map["resolution"].as<double>();
    const auto origin = map["origin"];
    if (!origin.IsSequence() || origin.size() != 3)
      fail(yaml_path, origin.Mark().line + 1, "'origin' is [x, y, yaw]");
    ox = origin[0].as<double>();
    oy = origin[1].as<double>();
    yaw = origin[2].as<double>();
    if (map["occupied_thresh"]) occupied = map["occupied_thresh"].as<double>();
    if (map["negate"]) negate = map["negate"].as<int>() != 0;
  } catch (const YAML::BadConversion& e) {
    fail(yaml_path, e.mark.line + 1, "not a number: " + e.msg);
  }
  if (!(resolution > 0))
    fail(yaml_path, map["resolution"].Mark().line + 1, "'resolution' must be positive");
  if (yaw != 0)
    fail(yaml_path, map["origin"].Mark().line + 1,
         "rotated maps (origin yaw ≠ 0) are not supported");
  (void)ox;  // pfnav's arena starts at its lower-left corner; the map's origin only shifts it
  (void)oy;
  const auto image_path =
      (std::filesystem::path(yaml_path).parent_path() / map["image"].as<std::string>()).string();
  const Image img = read_pgm(image_path);
  OccupancyMap out;
  out.width = img.width * resolution;
  out.height = img.height * resolution;
  // Occupied runs per row, then rows with the same run merged into taller boxes.
  struct Run {
    int begin, end;
    bool operator<(const Run& o) const { return begin != o.begin ? begin < o.begin : end < o.end; }
  };
  std::map<Run, int> open;  // run -> first row (from the bottom) of the box it grows
  const auto emit = [&](const Run& r, int first_row, int last_row) {
    const double x0 = r.begin * resolution, x1 = r.end * resolution;
    const double y0 = first_row * resolution, y1 = (last_row + 1) * resolution;
    out.obstacles.push_back({{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}, "map", {}});
  };
  for (int row = 0; row < img.height; ++row) {  // from the bottom of the image up
    const int r = img.height - 1 - row;
    std::map<Run, int> now;
    for (int c = 0; c < img.width;) {
      const auto occupied_at = [&](int col) {
        const int v = img.pixels[static_cast<std::size_t>(r) * img.width + col];
        const double p =
            negate ? static_cast<double>(v) / img.max : static_cast<double>(img.max - v) / img.max;
        return p > occupied;
      };
      if (!occupied_at(c)) {
        ++c;
        continue;
      }
      int e = c;
      while (e < img.width && occupied_at(e)) ++e;
      const Run run{c, e};
      const auto it = open.find(run);
      now[run] = it != open.end() ? it->second : row;
      c = e;
    }
    for (const auto& [run, first] : open) {
      if (!now.count(run)) emit(run, first, row - 1);
    }
    open = std::move(now);
  }
  for (const auto& [run, first] : open) emit(run, first, img.height - 1);
  return out;
}

}  // namespace pfnav::world
