// The compiled evaluator's inference and its entry points per instruction set (kernel_path.hpp).
// `flatten` inlines what an entry point calls only within its translation unit, so the row and
// the batch inference (compiled_rows.inc, compiled_batch.inc: one concern a file) are compiled
// here, together, once per target.

#include <algorithm>
#include <cmath>
#include <cstring>

#include "compiled_engine.hpp"
#include "compiled_simd.hpp"
#include "kernel_path.hpp"
#include "sampled_defuzzifiers.hpp"
#include "shape_kernels.hpp"
#include "tolerant.hpp"

// clang-format off
#include "compiled_rows.inc"
#include "compiled_batch.inc"
// clang-format on

namespace pfnav::fuzzy::detail {

// The entry points per instruction set (kernel_path.hpp): each inlines its body and everything
// the body calls here, compiled for its target.
PFNAV_KERNEL_BASELINE void CompiledEngine::infer_baseline(const double* inputs) {
  infer_body(inputs);
}
PFNAV_KERNEL_BASELINE void CompiledEngine::infer_batch_baseline(const double* inputs,
                                                                std::size_t rows,
                                                                double* defuzzified,
                                                                unsigned char* fired) {
  infer_batch_body(inputs, rows, defuzzified, fired);
}
PFNAV_KERNEL_V3 void CompiledEngine::infer_v3(const double* inputs) {
  infer_body(inputs);
}
PFNAV_KERNEL_V3 void CompiledEngine::infer_batch_v3(const double* inputs, std::size_t rows,
                                                    double* defuzzified, unsigned char* fired) {
  infer_batch_body(inputs, rows, defuzzified, fired);
}
PFNAV_KERNEL_V4 void CompiledEngine::infer_v4(const double* inputs) {
  infer_body(inputs);
}
PFNAV_KERNEL_V4 void CompiledEngine::infer_batch_v4(const double* inputs, std::size_t rows,
                                                    double* defuzzified, unsigned char* fired) {
  infer_batch_body(inputs, rows, defuzzified, fired);
}

}  // namespace pfnav::fuzzy::detail
