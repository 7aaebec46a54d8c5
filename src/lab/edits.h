#pragma once
//! The lab's model: the document shown and what is done to it (shapes and scenes opened, files
//! loaded, edge flips, regions retriangulated, vertices moved, edits undone and redone, a link's
//! edits replayed), with the messages the panel shows. Each call returns what changed.

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "document.h"
#include "exercises.h"
#include "file_load.h"
#include "mesh_id.h"
#include "messages.h"

namespace lab {

//! How far each scheme's normals moved at the last retriangulation (no vertex moving).
struct MovedReport {
  std::string text;  //!< empty: none on this mesh
  std::array<double, ddg::kSchemeCount> max{}, mean{};
};

//! Which edges random flips take: any interior edge (the surface changes too), or only those between
//! two coplanar triangles of a convex quad (ddg::flipKeepsSurface: only the cut changes).
enum class FlipMode { KeepSurface, AnyEdge };

//! A link's file opened from disk, waited for until the user opens it.
struct AwaitedFile {
  std::string linkText;  //!< the link's mesh field, kept in the address bar meanwhile
  OpenedFileBase file;
  std::vector<Edit> edits;
  std::vector<std::string> editTexts;
  std::optional<std::string> badEdit;
  std::size_t editCount = 0;  //!< the link's edits, the one that is none among them
};

//! One edit as undo takes it back and redo makes it again: a vertex moved, or the triangles edited.
//! The id before it is the id after without its last edit, which is this one.
struct HistoryStep {
  Edit edit;  //!< as the id records it
  const Scene* sceneBefore = nullptr;
  Vec3 from{0.0};  //!< a move: where the vertex was
  //! An edit of the triangles: the faces it changed and their corners before, or (where the face
  //! count changed: polygons split) every face before, as faceVertices and faceStart.
  std::vector<Index> faces, corners, faceStart;
  std::string what;
  bool surfaceKept = false;
};

class Editor {
public:
  explicit Editor(unsigned threads = 1) : doc_(threads) {}
  Document& document() { return doc_; }
  const Document& document() const { return doc_; }

  Messages messages;
  MovedReport moved;
  std::optional<AwaitedFile> awaited;
  double parseMs = 0.0;  //!< the last OBJ parse
  int meshesShown = 0;   //!< how many times a mesh was shown (a link's run of edits shows it once)
  const Scene* scene() const { return scene_; }

  //! A mesh id's text (a procedural shape or a scene, then edits): shown, then its edits replayed.
  //! False where it names no such mesh or the shape cannot be made (said in the panel).
  bool open(std::string_view idText, Change& change);
  Change openProcedural(const ProceduralBase& base);
  //! A scene, at `level` where it has levels (its default where none is given); the same scene at
  //! another level keeps the view.
  Change openScene(const Scene& scene, std::optional<int> level = std::nullopt);
  //! OBJ bytes: parsed, `release` called (the bytes may go), shown; a link's awaited file gets its
  //! edits replayed. False, with the located error in messages.error, where it does not load.
  bool loadObj(std::string_view bytes, const std::string& name, bool shipped, const std::function<void()>& release,
               Change& change);
  //! OBJ bytes to load in steps (loadObj's load, drawn between its steps); null, said in the panel,
  //! where there is not even the memory to begin.
  std::unique_ptr<FileLoad> beginLoad(std::string_view bytes, const std::string& name, bool shipped,
                                      std::function<void()> release);
  //! One step of a load: More while some is left; at its end the mesh shown as loadObj shows it
  //! (Shown), or the located error said and the mesh shown kept (Failed).
  LoadStep stepLoad(FileLoad& load, Change& change);
  //! A link's file opened from disk: waited for (the mesh shown stays). False where it names no file.
  bool await(std::string_view linkText);

  //! `count` random edges flipped (seeded), any edge or only those whose flip keeps the surface;
  //! how many flipped into `flipped`.
  Change flipRandomEdges(std::uint64_t seed, std::size_t count, std::size_t& flipped,
                         FlipMode mode = FlipMode::AnyEdge);
  //! The edge of vertices a and b (0-based) flipped.
  Change flipEdge(Index a, Index b);
  //! The faces within `rings` rings of `face` retriangulated.
  Change retriangulateRegion(Index face, int rings, ddg::RegionTriangulation how, std::uint64_t seed,
                             ddg::RegionReport& report);
  //! A link's edits on the mesh shown; stops at the first that does not apply (said, as the link
  //! spells it: `texts`, or where none is given, as links write it). False then.
  bool replay(const std::vector<Edit>& edits, const std::vector<std::string>& texts,
              const std::optional<std::string>& badEdit, Change& change);

  //! A drag: its start (the undo step), its steps (not in the id), its end (recorded in the id).
  bool beginDrag(Index v);
  Change dragTo(Index v, const Vec3& p);
  void endDrag();
  //! One recorded, undoable move.
  Change move(Index v, const Vec3& p);

  //! The last edit of any kind (a move or a drag, one flipRandomEdges, one flipped edge, one region)
  //! taken back, the id as it was before it; false where there is none or it could not be (said).
  //! A new edit ends what there was to redo; a mesh shown anew starts afresh, a link's edits then
  //! being its first steps.
  bool undo(Change& change);
  //! The last edit undone made again; false where there is none or it could not be.
  bool redo(Change& change);
  std::size_t undoSteps() const { return undo_.size(); }
  std::size_t redoSteps() const { return redo_.size(); }
  static constexpr std::size_t kHistorySteps = 256;  //!< the oldest go beyond

private:
  void replayAwaited(const AwaitedFile& waited, const std::string& name, Change& change);
  struct TriangleEdit {
    ddg::PolygonSoup soup;
    std::string what;
    Edit edit;
    bool surfaceKept = false;  //!< only the cut of flat quads changed
  };
  std::optional<TriangleEdit> randomFlipsOf(const ddg::SurfaceMesh& mesh, const RandomFlipsEdit& e,
                                            std::size_t& flipped);
  std::optional<TriangleEdit> edgeFlipOf(const ddg::SurfaceMesh& mesh, std::uint64_t a, std::uint64_t b);
  std::optional<TriangleEdit> regionOf(const ddg::SurfaceMesh& mesh, const RegionEdit& edit, ddg::RegionReport& report);
  std::optional<TriangleEdit> triangleEditOf(const ddg::SurfaceMesh& mesh, const Edit& edit);
  std::optional<ddg::SurfaceMesh> built(TriangleEdit& e, const ddg::SurfaceMesh& like);
  const ddg::VertexNormals& angleWeightedOf(const ddg::SurfaceMesh& mesh,
                                            std::optional<ddg::VertexNormals>& computed) const;
  Change shown(Change change, bool keepView);
  Change showRetriangulated(ddg::SurfaceMesh mesh, MeshId id, const std::string& what, bool surfaceKept,
                            HistoryStep* step = nullptr);
  Change retriangulate(TriangleEdit e, bool redoing = false);
  void report(const Normals& before, const std::string& what, const std::vector<Index>* changed, bool surfaceKept);
  Change moveTo(Index v, const Vec3& p);
  bool beginMove(Index v);
  //! Remembers the move begun, as an undo step; a new edit (not a redo) forgets what could be redone.
  void recordLastMove(bool redoing = false);
  Change moveOnce(Index v, const Vec3& p, bool redoing);
  void remember(HistoryStep&& step) noexcept;
  Change undoTriangles(const HistoryStep& step);
  Change redoStep(const HistoryStep& step);

  Document doc_;
  const Scene* scene_ = nullptr;
  std::vector<HistoryStep> undo_, redo_;
  std::optional<HistoryStep> move_;  // the move begun, recorded where its vertex moved
};

//! The meshes there are, as the panel names them where a link names none of them.
std::string knownMeshes();

}  // namespace lab
