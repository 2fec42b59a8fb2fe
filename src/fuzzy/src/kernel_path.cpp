#include "kernel_path.hpp"

#include <string>

#include "pfnav/fuzzy/evaluator.hpp"

namespace pfnav::fuzzy {

const char* kernel_path_name(KernelPath path) {
  switch (path) {
    case KernelPath::kAuto:
      return "auto";
    case KernelPath::kBaseline:
      return "x86-64";
    case KernelPath::kAvx2:
      return "x86-64-v3";
    case KernelPath::kAvx512:
      return "x86-64-v4";
  }
  return "?";
}

bool kernel_path_from_name(const std::string& name, KernelPath& path) {
  for (auto p :
       {KernelPath::kAuto, KernelPath::kBaseline, KernelPath::kAvx2, KernelPath::kAvx512}) {
    if (name == kernel_path_name(p)) {
      path = p;
      return true;
    }
  }
  return false;
}

bool kernel_path_available(KernelPath path) {
  switch (path) {
    case KernelPath::kAuto:
    case KernelPath::kBaseline:
      return true;
#if PFNAV_KERNEL_CLONES
    // The same feature sets as the target attributes (GCC's x86-64 micro-architecture levels,
    // which also check that the OS saves the vector registers).
    case KernelPath::kAvx2:
      return __builtin_cpu_supports("x86-64-v3");
    case KernelPath::kAvx512:
      return __builtin_cpu_supports("x86-64-v4");
#else
    case KernelPath::kAvx2:
    case KernelPath::kAvx512:
      return false;
#endif
  }
  return false;
}

KernelPath best_kernel_path() {
  if (kernel_path_available(KernelPath::kAvx512)) return KernelPath::kAvx512;
  if (kernel_path_available(KernelPath::kAvx2)) return KernelPath::kAvx2;
  return KernelPath::kBaseline;
}

}  // namespace pfnav::fuzzy
