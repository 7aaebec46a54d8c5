#pragma once
//! The speed figures of `normals-lab bench` and of the app's `normalsLab.bench()`: median
//! milliseconds of the plain-loop floor, each scheme, the five in one call, the six (the five and
//! Gauss curvature, as the app recomputes them) and a local update.

#include <array>
#include <string>
#include <vector>

#include "mesh.h"
#include "normals.h"

namespace ddg {

//! The median of a non-empty sample (of an even count, the upper of the middle two).
double medianOf(std::vector<double> sample);

//! Times the cases on `mesh` with up to `threads` threads over `repeat` rounds, each round calling
//! every case once, in turn, so that the machine changing pace for a while weighs on all of them
//! alike; returns one JSON object, {"vertices", "faces", "threads", "ms": {"plain-loop", the five
//! schemes' ids, "all", "six", "local-update"}}. The passes reuse `workspace` and `normals` as the app does.
//! The local update moves random vertices (seeded) and puts each back: mesh and normals end as they
//! began (every normal recomputed from the same positions, so the same bits), also when it throws
//! std::bad_alloc (it allocates only before a vertex moves).
std::string benchJson(SurfaceMesh& mesh, unsigned threads, int repeat, NormalsWorkspace& workspace,
                      std::array<VertexNormals, kSchemeCount>& normals);

}  // namespace ddg
