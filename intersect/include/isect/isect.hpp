// isect/isect.hpp — everything in the intersect library, in one include.
#pragma once

#include "isect/fp.hpp"
#include "isect/registry.hpp"
#include "isect/types.hpp"

#include "isect/triangle_badouel.hpp"
#include "isect/triangle_moller_trumbore.hpp"
#include "isect/triangle_segura_feito.hpp"
#include "isect/triangle_watertight.hpp"

#include "isect/box_slab.hpp"
#include "isect/box_slab_naive.hpp"
#include "isect/box_slab_robust.hpp"
#include "isect/box_slab_rcp.hpp"

#include "isect/sphere_algebraic.hpp"
#include "isect/sphere_geometric.hpp"
#include "isect/sphere_stable.hpp"

#include "isect/patch_bilinear.hpp"
#include "isect/patch_nearest.hpp"
#include "isect/patch_reshetov.hpp"
#include "isect/patch_two_triangles.hpp"

#include "isect/heightfield.hpp"
#include "isect/offset.hpp"

#include "isect/bvh.hpp"  // the BVH (build, collapse, traversal) and its N-wide node tests
