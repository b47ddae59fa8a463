// Writes the bits of cases 0..N-1 (seed 1) of every family of every primitive to stdout, for
// scripts/generator-portability.sh: the same output from every compiler and flag set means the
// generated cases do not depend on them.
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "isect/fuzz/generators.hpp"

using namespace isect;
using namespace isect::fuzz;

template <class Case> void dump(Primitive p, std::uint64_t n) {
  for (int f = 0; f < int(family_names(p).size()); ++f)
    for (std::uint64_t k = 0; k < n; ++k) {
      Case c;
      std::memset(static_cast<void*>(&c), 0, sizeof c);
      generate(f, 1, k, c);
      std::fwrite(&c, sizeof c, 1, stdout);
    }
}

int main(int argc, char** argv) {
  const std::uint64_t n = argc > 1 ? std::strtoull(argv[1], nullptr, 10) : 20000;
  dump<TriangleCase>(Primitive::triangle, n);
  dump<BoxCase>(Primitive::box, n);
  dump<SphereCase>(Primitive::sphere, n);
  dump<PatchCase>(Primitive::patch, n);
}
