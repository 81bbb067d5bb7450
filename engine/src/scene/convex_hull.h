// The convex hull of a point set as a closed triangle mesh (quickhull, double precision), enlarged so it
// strictly contains every input point. The motion mask draws it in place of a high-polygon mover: the
// hull contains the object, so its screen footprint, its shadow and the slabs around that shadow
// contain the object's (the mask stays conservative), with far fewer silhouette edges than the mesh.
#pragma once
#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "scene/scene.h"

namespace tavs::scene {

// nullopt when the points span no volume (all coplanar, collinear or equal, or fewer than 4). The mesh
// has outward (counter-clockwise from outside) winding, adjacency built and closed == true. Points
// within 1e-9 of the extent of a face are taken as on it; the hull is then scaled by 1 + 1e-5 about its
// centroid (plus 1e-7 of the extent), which moves every face out by more than that.
std::optional<Mesh> convexHull(const std::vector<glm::vec3>& points);

// A coarser convex polytope that still contains every point: the convex hull of the corners of the cells of
// a cells^3 lattice over the points' bounds that hold a point. It lies within one cell's diagonal of the
// points' hull and has O(cells^2) vertices however many points there are (a smooth hull of many thousand
// vertices becomes a few hundred to a few thousand). nullopt as convexHull.
std::optional<Mesh> latticeHull(const std::vector<glm::vec3>& points, int cells);

}  // namespace tavs::scene
