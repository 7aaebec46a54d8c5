#include "file_load.h"

namespace lab {

FileLoad::FileLoad(std::string_view bytes, std::string name_, bool shipped_, std::function<void()> release_)
    : name(std::move(name_)),
      shipped(shipped_),
      // A shipped mesh is named in links by its name, a file opened from disk by its fingerprint too.
      id{shipped ? MeshBase{ShippedBase{name}} : MeshBase{openedFileOf(bytes, name)}, {}},
      release(std::move(release_)),
      reader(bytes, name, &report) {}

FileLoad::~FileLoad() {
  if (release) release();
}

FileLoad::Stage FileLoad::stage() const {
  if (mesh) return Stage::SetUp;
  switch (reader.stage()) {
    case ddg::ObjReader::Stage::Lines:
      return Stage::Lines;
    case ddg::ObjReader::Stage::Faces:
      return Stage::Faces;
    default:
      return Stage::Mesh;
  }
}

double FileLoad::fraction() const { return mesh ? 0.0 : reader.fraction(); }

}  // namespace lab
