#include <algorithm>
#include <cctype>

#include "pfnav/fuzzy/fll.hpp"
#include "pfnav/fuzzy/formats.hpp"

namespace pfnav::fuzzy {

ModelFormat model_format_of(const std::string& path) {
  const auto dot = path.find_last_of('.');
  std::string ext = dot == std::string::npos ? "" : path.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == "fll") return ModelFormat::kFll;
  if (ext == "fis") return ModelFormat::kFis;
  if (ext == "fcl") return ModelFormat::kFcl;
  throw InputError(Diagnostic{
      path,
      {},
      "fis",
      "cannot tell the model format from the extension '" + ext + "' (expected .fll, .fis or .fcl)",
      {}});
}

Engine read_model(std::string_view text, ModelFormat format, const std::string& file) {
  switch (format) {
    case ModelFormat::kFis:
      return read_fis(text, file);
    case ModelFormat::kFcl:
      return read_fcl(text, file);
    default:
      return read_fll(text, file);
  }
}

Engine read_model_file(const std::string& path) {
  const auto format = model_format_of(path);
  return read_model(read_text_file(path), format, path);
}

std::string write_model(const Engine& engine, ModelFormat format) {
  switch (format) {
    case ModelFormat::kFis:
      return write_fis(engine);
    case ModelFormat::kFcl:
      return write_fcl(engine);
    default:
      return write_fll(engine);
  }
}

}  // namespace pfnav::fuzzy
