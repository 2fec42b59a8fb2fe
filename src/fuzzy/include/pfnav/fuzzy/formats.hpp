#pragma once
// The FIS model formats besides FLL: MATLAB's .fis and IEC 61131-7 FCL, read and written as
// fuzzylite 6 does; and the choice of format by file extension.

#include <string>
#include <string_view>

#include "pfnav/fuzzy/engine.hpp"

namespace pfnav::fuzzy {

enum class ModelFormat { kFll, kFis, kFcl };

// From a path's extension (.fll, .fis, .fcl; any case); InputError naming the path otherwise.
ModelFormat model_format_of(const std::string& path);

// Throw pfnav::InputError with file:line diagnostics.
Engine read_fis(std::string_view text, const std::string& file = "<input>");
Engine read_fcl(std::string_view text, const std::string& file = "<input>");
Engine read_model(std::string_view text, ModelFormat format, const std::string& file);
Engine read_model_file(const std::string& path);  // the format from the extension

// FIS keeps one set of operators and one defuzzifier for the whole engine (those of the first
// rule block and output) and has no resolution, locks or descriptions; a rule that mixes
// 'and' and 'or', or a hedge FIS has no code for, is an InputError.
std::string write_fis(const Engine& engine);
std::string write_fcl(const Engine& engine);
std::string write_model(const Engine& engine, ModelFormat format);

// fuzzylite's classification of an engine, as FIS's Type names it: mamdani, sugeno,
// tsukamoto, inverse tsukamoto, hybrid or unknown.
std::string engine_type(const Engine& engine);

}  // namespace pfnav::fuzzy
