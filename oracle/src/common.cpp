// Names of classes and features, and the per-thread statistics of the filtered oracle.
#include "isect/oracle.hpp"
#include "stats.hpp"

namespace isect::oracle {

const char* class_name(Class c) {
  switch (c) {
    case Class::interior: return "interior";
    case Class::boundary: return "boundary";
    case Class::miss: return "miss";
    case Class::degenerate: return "degenerate";
    case Class::invalid: return "invalid";
  }
  return "?";
}

const char* feature_name(Feature f) {
  switch (f) {
    case Feature::none: return "none";
    case Feature::edge_ab: return "edge_ab";
    case Feature::edge_bc: return "edge_bc";
    case Feature::edge_ca: return "edge_ca";
    case Feature::vertex_a: return "vertex_a";
    case Feature::vertex_b: return "vertex_b";
    case Feature::vertex_c: return "vertex_c";
  }
  return "?";
}

Stats stats() { return detail::g_stats; }
void reset_stats() { detail::g_stats = Stats{}; }

}  // namespace isect::oracle
