// The small deterministic generator of the edge-case search programs in scripts/ (SplitMix64):
// the same seed gives the same candidates on every machine.
#pragma once

struct Rng {
  unsigned long long s;
  unsigned long long next() {
    unsigned long long z = (s += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  }
  double uni() { return double(next() >> 11) * 0x1p-53; }
  int below(int n) { return int(next() % (unsigned long long)n); }
};
