#pragma once
//! Changing a triangulation without moving a vertex: the lever of every tessellation-dependence demo.

#include <cstdint>

#include "mesh.h"

namespace ddg {

//! Flips up to `count` interior edges of a triangle mesh, chosen at random (seeded): the two triangles
//! (a, b, c) and (b, a, d) around edge ab become (a, d, c) and (b, c, d). An edge is skipped when cd is
//! already an edge (the flip would make it non-manifold) or when either face is not a triangle.
//! Vertex positions are untouched. Returns the number of edges flipped.
std::size_t flipRandomEdges(PolygonSoup& soup, std::uint64_t seed, std::size_t count);

//! Flips the edge between vertices a and b by the same rule; false (and the soup untouched) when
//! there is no such interior edge between two triangles, or when the other diagonal is an edge already.
bool flipEdge(PolygonSoup& soup, Index a, Index b);

}  // namespace ddg
