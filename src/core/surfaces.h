#pragma once
//! The catalogue of procedural surfaces whose true normal (and mean and Gauss curvature) is known,
//! each meshed at any resolution with a chosen tessellation: same geometry, different triangulation.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "mesh.h"
#include "normals.h"

namespace ddg {

//! How a surface's parameter grid is cut into triangles.
enum class Tessellation : std::uint8_t {
  Regular,      //!< every quad split along the same diagonal
  Alternating,  //!< diagonals alternate in a checkerboard
  RandomFlips,  //!< each quad's diagonal chosen at random (seeded); on the icosphere, random edge flips
  Anisotropic,  //!< 4× more cells along u, half as many along v, regular diagonals: long thin triangles
  Fans,         //!< each 2 × 2 block of cells fanned from its centre: valence 8 beside valence 4
  Jitter,       //!< regular diagonals, vertices moved at random within the surface (in parameter space)
};
inline constexpr Tessellation kTessellations[] = {Tessellation::Regular,     Tessellation::Alternating,
                                                  Tessellation::RandomFlips, Tessellation::Anisotropic,
                                                  Tessellation::Fans,        Tessellation::Jitter};
std::string_view tessellationId(Tessellation t);
std::optional<Tessellation> tessellationFromId(std::string_view id);

//! The shapes' CLI ids, in catalogue order.
inline constexpr std::string_view kShapeIds[] = {"uv-sphere", "icosphere", "ellipsoid",      "torus",
                                                 "cylinder",  "saddle",    "monkey-saddle",  "bump",
                                                 "plane",     "cube",      "schwarz-lantern"};

struct ShapeOptions {
  int resolution = 0;  //!< cells along the main direction (icosphere: subdivisions); 0 = the shape's default
  std::optional<Tessellation> tessellation;  //!< nothing = the shape's default
  std::uint64_t seed = 1;                    //!< for random-flips and jitter
  bool quads = false;  //!< keep the grid's quads (regular and jitter only; not icosphere, lantern)
};

//! A generated mesh with its exact geometry per vertex. `exact.defined` is 0 where no single normal
//! is true (never, except on the cube, whose edge and corner vertices carry the angle-weighted answer:
//! the normalized sum of the faces' normals). Curvatures are 0 where undefined (the cube).
struct ShapeMesh {
  PolygonSoup soup;
  VertexNormals exact;
  std::vector<double> meanCurvature;   //!< H, positive where the outward surface is convex
  std::vector<double> gaussCurvature;  //!< K
  std::vector<std::uint8_t> boundary;  //!< 1 on the surface's boundary (cylinder ends, height-field rims)
};

//! The tessellations a shape supports (the first is its default).
std::vector<Tessellation> tessellationsOf(std::string_view shape);
//! The default resolution of a shape.
int defaultResolution(std::string_view shape);
//! Whether `shape` at `resolution` under tessellation t has the vertices of its regular tessellation
//! (the same positions in the same order): regular, alternating and random-flips always; fans at an
//! even resolution, except on the cube; anisotropic and jitter never.
bool keepsVertices(std::string_view shape, Tessellation t, int resolution);
//! Generates a shape; throws std::invalid_argument for an unknown shape or an unsupported tessellation.
ShapeMesh makeShape(std::string_view shape, const ShapeOptions& options = {});

}  // namespace ddg
