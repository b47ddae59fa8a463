// intersect/src/fma_clones.hpp — registry entries that call std::fma (the FMA methods, and the
// accurate rungs' double-word recomputation) are compiled twice, for FMA hardware and for any
// x86-64 (a libm call per fma there), and picked when the library is loaded (GNU ifunc). The
// answers are the same on both (std::fma is correctly rounded); only the speed differs.
#pragma once

#if defined(__GNUC__) && defined(__x86_64__) && !defined(__clang__)
#define ISECT_FMA_CLONES __attribute__((target_clones("fma", "default"), flatten))
#else
#define ISECT_FMA_CLONES
#endif
