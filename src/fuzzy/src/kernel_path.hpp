#pragma once
// Runtime dispatch of the compiled evaluator's hot loops. Each entry point has one copy per
// instruction set, made by the compiler from the same source: the copy carries a `target`
// attribute and `flatten`, so every function it calls in the translation unit is inlined into
// it and compiled for that target too. PFNAV_KERNEL_CLONES says whether this build has copies
// beyond the baseline (GCC on x86-64; other compilers and CPUs get the baseline only).

#define PFNAV_KERNEL_BASELINE __attribute__((flatten))
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define PFNAV_KERNEL_CLONES 1
#define PFNAV_KERNEL_V3 __attribute__((target("arch=x86-64-v3"), flatten))
#define PFNAV_KERNEL_V4 __attribute__((target("arch=x86-64-v4"), flatten))
#else
// Never selected (kernel_path_available says no), but defined so that the class is the same.
#define PFNAV_KERNEL_CLONES 0
#define PFNAV_KERNEL_V3 PFNAV_KERNEL_BASELINE
#define PFNAV_KERNEL_V4 PFNAV_KERNEL_BASELINE
#endif
