#pragma once
//! The mesh shown, as a link names it: a base (a procedural shape, an exercise scene, a shipped file,
//! a file opened from disk) and the edits made to it since, in order.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "mesh.h"
#include "surfaces.h"
#include "tessellation.h"

namespace lab {

using ddg::Index;
using ddg::Vec3;

//! SHAPE:RESOLUTION:TESSELLATION:SEED[:quads], as `normals-lab generate` takes them.
struct ProceduralBase {
  std::string shape;
  int resolution = 1;
  ddg::Tessellation tessellation = ddg::Tessellation::Regular;
  std::uint64_t seed = 1;
  bool quads = false;
  bool operator==(const ProceduralBase&) const = default;
};
//! scene:ID, one of the homework's exercise scenes; scene:ID:LEVEL, a scene with levels at that one.
struct SceneBase {
  std::string id;
  int level = 0;  //!< 0 in a scene without levels
  bool operator==(const SceneBase&) const = default;
};
//! file:NAME, a mesh of the site's teaching set.
struct ShippedBase {
  std::string name;
  bool operator==(const ShippedBase&) const = default;
};
//! obj:FINGERPRINT:NAME, a file opened from disk (a link names it, cannot carry it); links from
//! before fingerprints read obj:NAME, with an empty fingerprint.
struct OpenedFileBase {
  std::string fingerprint, name;
  bool operator==(const OpenedFileBase&) const = default;
};
using MeshBase = std::variant<ProceduralBase, SceneBase, ShippedBase, OpenedFileBase>;

//! move:V:X:Y:Z: vertex V (0-based here, 1-based in the text) moved to (X, Y, Z).
struct MoveEdit {
  std::uint64_t vertex = 0;
  Vec3 position{0.0};
  bool operator==(const MoveEdit&) const = default;
};
//! flips:SEED:COUNT: COUNT random edges flipped, drawn from SEED; pflips:SEED:COUNT: only edges
//! whose flip keeps the surface (ddg::flipKeepsSurface).
struct RandomFlipsEdit {
  std::uint64_t seed = 0, count = 0;
  bool keepSurface = false;
  bool operator==(const RandomFlipsEdit&) const = default;
};
//! flip:A-B: the edge of vertices A and B (0-based here, 1-based in the text) flipped.
struct FlipEdit {
  std::uint64_t a = 0, b = 0;
  bool operator==(const FlipEdit&) const = default;
};
//! region:FACE:RINGS:delaunay|random:SEED: the faces within RINGS rings of FACE (0-based here)
//! retriangulated.
struct RegionEdit {
  std::uint64_t face = 0;
  int rings = 0;
  ddg::RegionTriangulation how = ddg::RegionTriangulation::Delaunay;
  std::uint64_t seed = 0;
  bool operator==(const RegionEdit&) const = default;
};
using Edit = std::variant<MoveEdit, RandomFlipsEdit, FlipEdit, RegionEdit>;

//! The most rings a region edit takes (a link's larger count is held to it).
inline constexpr int kMaxRegionRings = 64;

struct MeshId {
  MeshBase base;
  std::vector<Edit> edits;
  bool operator==(const MeshId&) const = default;
};

//! A mesh id read from a link: the id, and the first part after its base that is no edit (the
//! edits before it are kept, as a replay applies them before it stops there).
struct ParsedMeshId {
  MeshId id;
  std::vector<std::string> editTexts;  //!< each edit as the link spells it (its errors quote it)
  std::optional<std::string> badEdit;
};
//! Reads TEXT; none where its base names no shape, scene or file (`why` says so). Numbers are read
//! leniently, as links always were (text where a number goes reads as 0), and a shape's defaults
//! made explicit (a resolution of 0 or less, a tessellation it does not name: the shape's).
std::optional<ParsedMeshId> parseMeshId(std::string_view text, std::string* why = nullptr);
//! One edit's text; none where it is no edit.
std::optional<Edit> parseEdit(std::string_view text);
//! The edits of "…+EDIT+EDIT" (what comes before the first '+' is none of them), as ParsedMeshId
//! holds them.
ParsedMeshId parseEdits(std::string_view text);

//! The id as links write it (the inverse of parseMeshId on what it returns).
std::string formatMeshId(const MeshId& id);
std::string formatBase(const MeshBase& base);
std::string formatEdit(const Edit& edit);

//! The panel's name for the mesh: the base (a file by its name), then the edits counted by kind.
std::string meshLabel(const MeshId& id);
//! What the Mesh section says is shown: the shape of its controls, a teaching-set file, a file
//! opened from disk, or an exercise scene (none of which the shape controls made).
std::string shownMesh(const MeshId& id);

//! The id of a file opened from disk with these bytes and this name.
OpenedFileBase openedFileOf(std::string_view bytes, std::string_view name);

//! "1 face", "2 faces".
std::string counted(std::size_t n, const char* one, const char* many = nullptr);

}  // namespace lab
