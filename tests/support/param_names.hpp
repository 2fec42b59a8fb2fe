#pragma once
// Test parameter names from file paths: gtest allows only [A-Za-z0-9_].

#include <cctype>
#include <string>

#include <gtest/gtest.h>

namespace pfnav::testing {

inline std::string sanitized_param_name(const ::testing::TestParamInfo<std::string>& param) {
  std::string name = param.param;
  for (auto& c : name) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  return name;
}

}  // namespace pfnav::testing
