// isect/verdict.hpp: the one rule the report, the campaigns and the fuzz targets decide by.
#include <catch2/catch.hpp>

#include "isect/verdict.hpp"

using namespace isect;
using namespace isect::oracle;

TEST_CASE("verdict: every class, hit or miss, under the contracts that change it") {
  const unsigned none = 0, nonan = kNoNaN, cons = kConservative | kNoNaN;
  for (unsigned c : {none, nonan, cons}) {
    CHECK(verdict(true, Class::interior, c) == Verdict::right);
    CHECK(verdict(false, Class::interior, c) == Verdict::false_miss);
    CHECK(verdict(true, Class::miss, c) == Verdict::false_hit);
    CHECK(verdict(false, Class::miss, c) == Verdict::right);
    CHECK(verdict(true, Class::degenerate, c) == Verdict::either);
    CHECK(verdict(false, Class::degenerate, c) == Verdict::either);
    CHECK(verdict(true, Class::boundary, c) == Verdict::either);
  }
  // Invalid input: a defined miss only for kNoNaN methods; undefined (either) for the others.
  CHECK(verdict(true, Class::invalid, none) == Verdict::either);
  CHECK(verdict(false, Class::invalid, none) == Verdict::either);
  CHECK(verdict(true, Class::invalid, nonan) == Verdict::false_hit);
  CHECK(verdict(false, Class::invalid, nonan) == Verdict::right);
  // A boundary hit is promised only by conservative methods.
  CHECK(verdict(false, Class::boundary, none) == Verdict::either);
  CHECK(verdict(false, Class::boundary, cons) == Verdict::boundary_miss);
}

TEST_CASE("breaks_contract: what the fuzz targets abort on") {
  const unsigned nonan = kNoNaN, cons = kConservative | kNoNaN;
  CHECK(breaks_contract(verdict(true, Class::invalid, nonan), Class::invalid, nonan));
  CHECK(!breaks_contract(verdict(true, Class::miss, nonan), Class::miss, nonan));  // false hits are allowed
  CHECK(!breaks_contract(verdict(false, Class::interior, nonan), Class::interior, nonan));
  CHECK(breaks_contract(verdict(false, Class::interior, cons), Class::interior, cons));
  CHECK(breaks_contract(verdict(false, Class::boundary, cons), Class::boundary, cons));
  CHECK(!breaks_contract(verdict(true, Class::miss, cons), Class::miss, cons));  // conservative: hits may be false
}

TEST_CASE("group_verdict: a leak is a hit exact union that no member's answer hits") {
  CHECK(!group_verdict(false, false).counted);
  CHECK(!group_verdict(false, true).leak);
  CHECK(group_verdict(true, true).counted);
  CHECK(!group_verdict(true, true).leak);
  CHECK(group_verdict(true, false).leak);
}
