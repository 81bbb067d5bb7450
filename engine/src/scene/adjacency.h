// Triangle adjacency for the shadow-volume geometry shader (layout in scene.h, Mesh::adjacency).
#pragma once
#include "scene/scene.h"

namespace tavs::scene {

// Fills mesh.adjacency (6 indices per triangle), mesh.closed, mesh.outward and mesh.boundsMin/Max from
// mesh.positions and mesh.indices.
//  - Topology is by exact position: vertices split only for normals (hard edges) are welded, so a
//    cube with 24 vertices is still closed. -0.0 and +0.0 weld.
//  - Degenerate triangles (a repeated position, or collinear corners) are nobody's neighbour; their
//    own adjacency entries are all "boundary".
//  - An edge shared by 3+ triangles pairs the first two (in index order); the rest see a boundary.
//  - closed: there is at least one non-degenerate triangle and every edge of those is shared by
//    exactly two of them with opposite winding (a closed, consistently oriented 2-manifold).
//  - outward: closed, and each connected piece's signed volume is positive (it winds counter-clockwise seen
//    from outside); a piece of zero or negative volume (a flat one, a hollow's inner wall) makes it false.
// Sort-based, O(n log n): ~1M triangles in well under a second on one core.
void buildAdjacency(Mesh& mesh);

}  // namespace tavs::scene
