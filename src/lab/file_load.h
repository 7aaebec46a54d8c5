#pragma once
//! A file being loaded a step at a time: the OBJ read in steps, then the mesh to be shown.

#include <functional>
#include <optional>
#include <string>
#include <string_view>

#include "mesh_id.h"
#include "obj_io.h"

namespace lab {

//! A file being loaded a step at a time, for a page that draws its progress between the steps:
//! made by Editor::beginLoad, read on by Editor::stepLoad. Dropped unfinished, it frees the bytes.
struct FileLoad {
  enum class Stage { Lines, Faces, Mesh, SetUp };  //!< SetUp: the mesh read, to be shown (its normals)
  FileLoad(std::string_view bytes, std::string name, bool shipped, std::function<void()> release);
  ~FileLoad();
  FileLoad(const FileLoad&) = delete;  // the reader holds the address of `report`
  FileLoad& operator=(const FileLoad&) = delete;
  Stage stage() const;
  double fraction() const;  //!< of the stage, 0 to 1

  std::string name;
  bool shipped;
  MeshId id;
  std::function<void()> release;  //!< frees the bytes: called once they are read
  ddg::ObjReadReport report;
  ddg::ObjReader reader;
  std::optional<ddg::SurfaceMesh> mesh;  //!< read, to be shown
  double parseMs = 0.0;                  //!< the steps' work, not the waits between them
};
enum class LoadStep { More, Shown, Failed };

}  // namespace lab
