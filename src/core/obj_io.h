#pragma once
//! Wavefront OBJ input (through tinyobjloader) and output, with errors located as file:line.

#include <iosfwd>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "mesh.h"
#include "normals.h"

namespace ddg {

//! Bad input, located: what() is "file:line: message" (or "file: message" where no line applies).
class InputError : public std::runtime_error {
public:
  InputError(std::string file, std::size_t line, const std::string& message);
  std::string file;
  std::size_t line;  //!< 1-based; 0 when the error concerns the whole file
  std::string message;
};

//! What reading an OBJ found besides the mesh: located warnings, one per line of text.
struct ObjReadReport {
  std::vector<std::string> warnings;
};

//! An OBJ read from memory in steps, for a caller that draws between them (the page's progress bar):
//! the read readObjFromBuffer runs to its end. The bytes must outlive the Lines stage (the stage
//! after it reads copies of them); step() throws InputError where they are not a mesh.
class ObjReader {
public:
  enum class Stage { Lines, Faces, Mesh, Done };  //!< each line indexed, the faces read, the mesh built
  ObjReader(std::string_view bytes, std::string name, ObjReadReport* report = nullptr,
            const std::string* directory = nullptr);
  ~ObjReader();
  ObjReader(ObjReader&&) noexcept;
  ObjReader& operator=(ObjReader&&) noexcept;
  //! Reads on: a megabyte of lines or of faces, or the mesh's build; returns whether more is left.
  bool step();
  Stage stage() const;
  double fraction() const;  //!< how much of the stage is done, 0 to 1 (the mesh's build: 0 until it is)
  SurfaceMesh take();       //!< once done: the mesh

private:
  void stepLines();
  void stepFaces();
  struct State;
  std::unique_ptr<State> state_;
};

//! Reads an OBJ file: polygons kept as they are, negative (relative) indices resolved, vn/vt and
//! materials ignored (a missing mtllib file is a warning). Throws InputError.
SurfaceMesh readObj(const std::string& path, ObjReadReport* report = nullptr);
//! Reads OBJ text from memory (what the browser hands over); name is used in messages.
SurfaceMesh readObjFromBuffer(std::string_view bytes, const std::string& name, ObjReadReport* report = nullptr);

//! Writes the mesh as OBJ, with one `vn` per vertex (0 0 0 where the normal is undefined) when
//! normals are given, and faces as `f v//vn`.
void writeObj(std::ostream& out, const SurfaceMesh& mesh, const VertexNormals* normals = nullptr,
              std::string_view comment = {});
//! The comment `normals-lab export` writes: the scheme, and how many of its normals are undefined.
std::string exportComment(Scheme scheme, const VertexNormals& normals);
//! The mesh with the scheme's normals, as `normals-lab export` writes the file (the app's export).
std::string objWithNormals(const SurfaceMesh& mesh, const VertexNormals& normals, Scheme scheme);
//! The normals as `normals-lab normals` prints them: vertex,nx,ny,nz,defined, vertices from 0, %.17g.
std::string normalsCsv(const VertexNormals& normals);
//! Writes to a file atomically (a temporary file renamed into place): never a partial file.
void writeObjFile(const std::string& path, const SurfaceMesh& mesh, const VertexNormals* normals = nullptr,
                  std::string_view comment = {});

}  // namespace ddg
