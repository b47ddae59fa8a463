// isect/verdict.hpp — the one rule for "is this answer right?": a method's hit or miss against the
// exact class, under the method's contract flags (registry.hpp). `isect report suites`, the fuzz
// campaigns and the libFuzzer targets all decide with these functions, so the three agree on every
// case, `invalid` input included.
#pragma once

#include <cstdint>

#include "isect/oracle.hpp"
#include "isect/registry.hpp"

namespace isect::oracle {

enum class Verdict : std::uint8_t {
  right,          // the answer the exact class asks for
  either,         // the class admits both answers (boundary, degenerate; invalid input for a method
                  // without kNoNaN, whose answer there is undefined)
  false_miss,     // an interior hit missed
  false_hit,      // a miss hit, or invalid input hit by a kNoNaN method (a defined miss)
  boundary_miss,  // a boundary hit missed by a kConservative method (it promises the closed shape)
};

constexpr Verdict verdict(bool hit, Class cls, unsigned contract) {
  switch (cls) {
    case Class::interior: return hit ? Verdict::right : Verdict::false_miss;
    case Class::miss: return hit ? Verdict::false_hit : Verdict::right;
    case Class::invalid:
      if (!(contract & kNoNaN)) return Verdict::either;
      return hit ? Verdict::false_hit : Verdict::right;
    case Class::boundary:
      return !hit && (contract & kConservative) ? Verdict::boundary_miss : Verdict::either;
    case Class::degenerate: return Verdict::either;
  }
  return Verdict::either;
}

// Whether the verdict breaks a documented contract (what the libFuzzer targets abort on): a hit on
// invalid input for kNoNaN methods, and any miss of an exact hit for kConservative ones.
constexpr bool breaks_contract(Verdict v, Class cls, unsigned contract) {
  if (v == Verdict::false_hit) return cls == Class::invalid;  // only kNoNaN methods get false_hit there
  if (v == Verdict::boundary_miss) return true;
  return v == Verdict::false_miss && (contract & kConservative);
}

// A group: one ray against the triangles around a shared edge or vertex. It counts when the exact
// union is hit; it leaks when the method hits none of its members.
struct GroupVerdict {
  bool counted = false, leak = false;
};
constexpr GroupVerdict group_verdict(bool exact_union_hit, bool method_hit_any) {
  return {exact_union_hit, exact_union_hit && !method_hit_any};
}

}  // namespace isect::oracle
