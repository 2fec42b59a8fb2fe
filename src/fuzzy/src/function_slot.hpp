#pragma once
// A Function term's formula, bound to the evaluator's variable values and `x` (compiled in
// evaluator_compile.cpp, evaluated in evaluator.cpp).

#include <muParser.h>

#include "pfnav/fuzzy/evaluator.hpp"

namespace pfnav::fuzzy {

struct Evaluator::FunctionSlot {
  mu::Parser parser;
};

}  // namespace pfnav::fuzzy
