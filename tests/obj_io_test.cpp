// OBJ input and output.
#include "obj_io.h"

#include <algorithm>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <optional>
#include <sstream>
#include <thread>
#if !defined(__EMSCRIPTEN__)
#include <sys/stat.h>
#endif

#include <gtest/gtest.h>

#include "geometry.h"
#include "shapes.h"
#include "test_util.h"

namespace ddg {
namespace {

std::string errorOf(const std::string& text) {
  try {
    readObjFromBuffer(text, "t.obj");
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(ObjIo, KeepsPolygonsAndIgnoresNormalsAndTexcoords) {
  const std::string text =
      "# a quad and a triangle\n"
      "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 2 0.5 0\n"
      "vn 0 0 1\nvt 0 0\n"
      "f 1/1/1 2/1/1 3/1/1 4/1/1\n"
      "f 2//1 5//1 3//1\n";
  const SurfaceMesh m = readObjFromBuffer(text, "t.obj");
  EXPECT_EQ(m.nVertices(), 5u);
  ASSERT_EQ(m.nFaces(), 2u);
  EXPECT_EQ(m.faceDegree(0), 4u);
  EXPECT_EQ(m.faceDegree(1), 3u);
  EXPECT_EQ(m.tailVertex(m.faceHalfedge(1) + 1), 4u);
  EXPECT_NEAR(totalArea(m), 1.5, 1e-15);
}

TEST(ObjIo, ResolvesNegativeIndicesAndCrlfAndByteOrderMark) {
  const std::string text = "\xEF\xBB\xBFv 0 0 0\r\nv 1 0 0\r\nv 0 1 0\r\nf -3 -2 -1\r\nv 1 1 0\r\nf 2 4 3\r\n";
  const SurfaceMesh m = readObjFromBuffer(text, "t.obj");
  EXPECT_EQ(m.nVertices(), 4u);
  ASSERT_EQ(m.nFaces(), 2u);
  EXPECT_EQ(m.tailVertex(0), 0u);
  EXPECT_EQ(m.tailVertex(2), 2u);
}

TEST(ObjIo, FacesInSeveralGroupsKeepFileOrder) {
  const std::string text =
      "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\ng first\nf 1 2 3\no second\nf 2 4 3\ng third\nf 1 3 4\n";
  const SurfaceMesh m = readObjFromBuffer(text, "t.obj");
  ASSERT_EQ(m.nFaces(), 3u);
  EXPECT_EQ(m.tailVertex(m.faceHalfedge(1)), 1u);
  EXPECT_EQ(m.tailVertex(m.faceHalfedge(2)), 0u);
}

TEST(ObjIo, KeepsFacesOfMoreThan255Vertices) {
  // tinyobjloader counts face sizes in a byte; the reader must not wrap a 300-gon to 44 vertices.
  std::string text;
  const int n = 300;
  for (int i = 0; i < n; ++i)
    text +=
        "v " + std::to_string(std::cos(2 * M_PI * i / n)) + " " + std::to_string(std::sin(2 * M_PI * i / n)) + " 0\n";
  text += "f";
  for (int i = 1; i <= n; ++i) text += " " + std::to_string(i);
  text += "\n";
  const SurfaceMesh m = readObjFromBuffer(text, "t.obj");
  ASSERT_EQ(m.nFaces(), 1u);
  EXPECT_EQ(m.faceDegree(0), Index(n));
  EXPECT_NEAR(totalArea(m), M_PI, 1e-3);
}

TEST(ObjIo, ErrorsAreLocated) {
  EXPECT_EQ(errorOf(""), "t.obj: the mesh has no faces");
  EXPECT_EQ(errorOf("v 0 0 0\nv 1 0 0\n"), "t.obj: the mesh has no faces");
  EXPECT_EQ(errorOf("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2\n"), "t.obj:4: a face needs at least 3 vertices, this one has 2");
  EXPECT_EQ(errorOf("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 0\n"), "t.obj:4: vertex index 0 (OBJ indices start at 1)");
  EXPECT_EQ(errorOf("v 0 0 0\nv 1 0 0\nv 0 1 0\n\nf 1 2 7\n"),
            "t.obj:5: face uses vertex 7, but there are only 3 vertices");
  EXPECT_EQ(errorOf("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 -4\n"),
            "t.obj:4: relative index -4 reaches before the first vertex (3 defined so far)");
  EXPECT_EQ(errorOf("v 0 0 0\nv 1 nan 0\nv 0 1 0\nf 1 2 3\n"), "t.obj:2: vertex 2 has a non-finite coordinate (nan)");
  EXPECT_EQ(errorOf("v 0 0 0\nv 1 0 0\nv 0 1 inf\nf 1 2 3\n"), "t.obj:3: vertex 3 has a non-finite coordinate (inf)");
  EXPECT_EQ(errorOf("v 0 0 0\nv 1 zero 0\n"), "t.obj:2: cannot read 'zero' as a coordinate");
  EXPECT_EQ(errorOf("v 0 0\n"), "t.obj:1: a vertex needs 3 coordinates, this one has 2");
  EXPECT_EQ(errorOf("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 2\n"), "t.obj:4: the face repeats vertex 2");
  EXPECT_EQ(errorOf("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 1 2 3\nf 1 4 3\n"),
            "t.obj:6: this face and the face on line 5 run through edge 3-1 in the same direction (inconsistent "
            "orientation, or a duplicated face)");
  EXPECT_EQ(errorOf("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 -1 0\nv 0 0 1\nf 1 2 3\nf 2 1 4\nf 1 2 5\n"),
            "t.obj:8: edge 1-2 is shared by 3 faces (lines 6, 7, 8)");
  EXPECT_EQ(errorOf(std::string("v 0 0 0\n\x7f"
                                "ELF\x01\x01\0\0",
                                15)),
            "t.obj:2: binary data (a NUL byte): this is not an OBJ text file");
}

TEST(ObjIo, MissingFileIsAnError) {
  try {
    readObj("/nonexistent/mesh.obj");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "/nonexistent/mesh.obj: cannot open: No such file or directory");
    EXPECT_EQ(e.line, 0u);
  }
}

TEST(ObjIo, ADirectoryIsAnError) {
  try {
    readObj(::testing::TempDir());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), ::testing::TempDir() + ": is a directory, not an OBJ file");
    EXPECT_EQ(e.line, 0u);
  }
}

TEST(ObjIo, MaterialLibraryIsAWarningNotAnError) {
  ObjReadReport report;
  const SurfaceMesh m =
      readObjFromBuffer("mtllib absent.mtl\nusemtl red\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", "t.obj", &report);
  EXPECT_EQ(m.nFaces(), 1u);
  ASSERT_EQ(report.warnings.size(), 1u);
  EXPECT_EQ(report.warnings[0], "t.obj:1: material library 'absent.mtl' is not loaded (materials are not used)");
}

TEST(ObjIo, FacesDegenerateOnlyBecauseTheyAreSmallAreSaidToBe) {
  // A cube of triangles at 1e-100: every face's area squared underflows, none is thin.
  std::ostringstream tiny;
  const PolygonSoup cube = ddg::cube(1, false, Diagonals::Regular);
  for (const Vec3& p : cube.positions)
    tiny << "v " << p.x * 1e-100 << ' ' << p.y * 1e-100 << ' ' << p.z * 1e-100 << '\n';
  for (std::size_t f = 0; f < cube.nFaces(); ++f) {
    tiny << 'f';
    for (std::uint32_t k = cube.faceStart[f]; k < cube.faceStart[f + 1]; ++k) tiny << ' ' << cube.faceVertices[k] + 1;
    tiny << '\n';
  }
  ObjReadReport report;
  const SurfaceMesh m = readObjFromBuffer(tiny.str(), "tiny.obj", &report);
  ASSERT_EQ(report.warnings.size(), 4u);
  const std::size_t firstFaceLine = cube.positions.size() + 1;
  EXPECT_EQ(report.warnings[0].rfind(
                "tiny.obj:" + std::to_string(firstFaceLine) +
                    ": face 1 is degenerate only because it is small: the square of its area underflows (edges ",
                0),
            0u)
      << report.warnings[0];
  EXPECT_NE(report.warnings[0].find("e-100 long at most; scaled up, it has a normal): it contributes to no normal"),
            std::string::npos)
      << report.warnings[0];
  EXPECT_EQ(report.warnings[3], "tiny.obj: " + std::to_string(m.nFaces()) + " degenerate faces in all, " +
                                    std::to_string(m.nFaces()) +
                                    " of them only because they are small (scale the mesh up)");
  // A thin face at the same size is degenerate at any size: said as before.
  ObjReadReport thinReport;
  readObjFromBuffer("v 0 0 0\nv 1e-100 0 0\nv 0 1e-100 0\nv 1e-100 1e-112 0\nf 1 2 3\nf 1 4 2\n", "thin.obj",
                    &thinReport);
  ASSERT_EQ(thinReport.warnings.size(), 2u);
  EXPECT_EQ(
      thinReport.warnings[1],
      "thin.obj:6: face 2 is degenerate (zero area, or too thin for a reliable normal): it contributes to no normal");
}

TEST(ObjIo, WriteThenReadGivesTheSameMeshAndNormalsToTheLastBit) {
  PolygonSoup s = cube(2, /*quads=*/false, Diagonals::Random, 5);
  test::jitter(s, 0.1, 6);
  const SurfaceMesh m{s};
  const VertexNormals n = vertexNormals(m, Scheme::AngleWeighted);
  std::ostringstream out;
  writeObj(out, m, &n, "angle-weighted");
  const std::string text = out.str();
  EXPECT_NE(text.find("# angle-weighted\n"), std::string::npos);
  const SurfaceMesh back = readObjFromBuffer(text, "back.obj");
  ASSERT_EQ(back.nVertices(), m.nVertices());
  ASSERT_EQ(back.faceVertices(), m.faceVertices());
  for (Index v = 0; v < m.nVertices(); ++v) EXPECT_EQ(back.position(v), m.position(v));  // %.17g is exact
  // The vn lines carry the normals, one per vertex, referenced as v//v.
  std::istringstream in(text);
  std::string line;
  Index k = 0;
  while (std::getline(in, line))
    if (line.rfind("vn ", 0) == 0) {
      Vec3 p;
      std::sscanf(line.c_str(), "vn %lf %lf %lf", &p.x, &p.y, &p.z);
      EXPECT_EQ(p, n.normal[k++]);
    }
  EXPECT_EQ(k, m.nVertices());
  EXPECT_NE(text.find("f 1//1 "), std::string::npos);
}

TEST(ObjIo, ReadsAFileOfManyChunksAsOne) {
  // The reader takes the text 64 KiB and tinyobjloader a megabyte of face lines at a time: across
  // the seams (with \r\n endings too) the mesh and the line numbers must come out as from one piece.
  const SurfaceMesh m{icosphere(6)};  // 81,920 faces: 4 MB of text
  std::ostringstream out;
  writeObj(out, m);
  for (const bool crlf : {false, true}) {
    std::string text = out.str();
    if (crlf) {
      std::string withCr;
      for (char c : text) withCr += c == '\n' ? std::string("\r\n") : std::string(1, c);
      text = withCr;
    }
    ASSERT_GT(text.size() - text.find("\nf "), std::size_t(1) << 20);  // the face lines: more than a megabyte
    const SurfaceMesh back = readObjFromBuffer(text, "big.obj");
    ASSERT_EQ(back.faceVertices(), m.faceVertices());
    ASSERT_EQ(back.positions(), m.positions());
    const std::size_t lines = std::size_t(std::count(text.begin(), text.end(), '\n'));
    EXPECT_EQ(errorOf(text + "f 1 2 99999999\n"), "t.obj:" + std::to_string(lines + 1) +
                                                      ": face uses vertex 99999999, but there are only " +
                                                      std::to_string(m.nVertices()) + " vertices");
  }
}

TEST(ObjIo, ReadInStepsTheStagesComeInTurnAndTheMeshIsTheOneRead) {
  const SurfaceMesh m{icosphere(6)};  // 4 MB of text: several steps of lines and of faces
  std::ostringstream out;
  writeObj(out, m);
  const std::string text = out.str() + "mtllib shiny.mtl\n";
  ObjReadReport whole, stepped;
  const SurfaceMesh once = readObjFromBuffer(text, "big.obj", &whole);
  ObjReader reader(text, "big.obj", &stepped);
  std::vector<int> stepsOf(4, 0);
  double last = -1.0;
  ObjReader::Stage stage = reader.stage();
  for (bool more = true; more;) {
    EXPECT_GE(reader.fraction(), stage == reader.stage() ? last : 0.0);
    stage = reader.stage(), last = reader.fraction();
    ++stepsOf[int(stage)];
    more = reader.step();
    EXPECT_GE(int(reader.stage()), int(stage));  // never back
  }
  EXPECT_EQ(reader.fraction(), 1.0);
  EXPECT_GE(stepsOf[int(ObjReader::Stage::Lines)], 4);
  EXPECT_GE(stepsOf[int(ObjReader::Stage::Faces)], 2);
  EXPECT_EQ(stepsOf[int(ObjReader::Stage::Mesh)], 1);
  const SurfaceMesh back = reader.take();
  EXPECT_EQ(back.faceVertices(), once.faceVertices());
  EXPECT_EQ(back.positions(), once.positions());
  EXPECT_EQ(stepped.warnings, whole.warnings);
  ASSERT_EQ(stepped.warnings.size(), 1u);  // the material library
  // Bad text: the same located error, thrown by the step that reaches it.
  const std::string bad = text + "f 1 2 99999999\n";
  ObjReader broken(bad, "t.obj");
  std::string error;
  try {
    while (broken.step()) {}
  } catch (const InputError& e) {
    error = e.what();
  }
  EXPECT_EQ(error, errorOf(bad));
  EXPECT_NE(error, "");
}

TEST(ObjIo, WriteObjFileLeavesNoPartialFileWhenItCannotWrite) {
  const SurfaceMesh m{icosphere(0)};
  EXPECT_THROW(writeObjFile("/nonexistent-dir/out.obj", m), InputError);
  const std::string path = ::testing::TempDir() + "normals_lab_io_test.obj";
  writeObjFile(path, m);
  EXPECT_EQ(readObj(path).nFaces(), 20u);
  EXPECT_FALSE(std::ifstream(path + ".tmp").good());
  std::remove(path.c_str());
}

// The app's exports are the CLI's bytes: the OBJ `export` writes (read back: the same
// positions), and the CSV `normals` prints, undefined normals as 0 0 0.
TEST(ObjIo, TheExportsAreTheCLIsBytesAndReadBackToTheSameMesh) {
  SurfaceMesh m{gridPlane(3, 3, /*quads=*/false)};
  const VertexNormals normals = vertexNormals(m, Scheme::MeanCurvature);  // undefined on the flat plane
  ASSERT_GT(normals.countUndefined(), 0u);
  const std::string text = objWithNormals(m, normals, Scheme::MeanCurvature);
  const std::string path = ::testing::TempDir() + "normals_lab_export_test.obj";
  writeObjFile(path, m, &normals, exportComment(Scheme::MeanCurvature, normals));
  std::ifstream file(path, std::ios::binary);
  EXPECT_EQ(text, std::string(std::istreambuf_iterator<char>(file), {}));
  std::remove(path.c_str());
  EXPECT_NE(text.find("# vertex normals: mean-curvature; " + std::to_string(normals.countUndefined()) + " undefined"),
            std::string::npos);
  const SurfaceMesh back = readObjFromBuffer(text, "export.obj");
  EXPECT_EQ(back.positions(), m.positions());
  const std::string csv = normalsCsv(vertexNormals(m, Scheme::AngleWeighted));
  EXPECT_EQ(csv.rfind("vertex,nx,ny,nz,defined\n0,", 0), 0u);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), std::ptrdiff_t(m.nVertices()) + 1);
  EXPECT_NE(normalsCsv(normals).find(",0,0,0,0\n"), std::string::npos);
}

#if !defined(__EMSCRIPTEN__)
TEST(ObjIo, ReadsAPipeAsItReadsAFile) {
  // A file is read in one piece of its size; a pipe has no size, and is read as a stream: the same
  // mesh either way.
  const SurfaceMesh m{icosphere(3)};
  std::ostringstream out;
  writeObj(out, m);
  const std::string path = ::testing::TempDir() + "normals_lab_io_test.fifo";
  std::remove(path.c_str());
  ASSERT_EQ(mkfifo(path.c_str(), 0600), 0);
  std::signal(SIGPIPE, SIG_IGN);  // a reader that stopped early fails the test, not the process
  std::thread writer([&] { std::ofstream(path, std::ios::binary) << out.str(); });
  std::optional<SurfaceMesh> back;
  EXPECT_NO_THROW(back.emplace(readObj(path)));
  writer.join();
  std::remove(path.c_str());
  ASSERT_TRUE(back);
  EXPECT_EQ(back->faceVertices(), m.faceVertices());
  EXPECT_EQ(back->positions(), m.positions());
  const std::string file = ::testing::TempDir() + "normals_lab_io_test_file.obj";
  std::ofstream(file, std::ios::binary) << out.str();
  const SurfaceMesh fromFile = readObj(file);
  std::remove(file.c_str());
  EXPECT_EQ(fromFile.faceVertices(), m.faceVertices());
  EXPECT_EQ(fromFile.positions(), m.positions());
}
#endif

}  // namespace
}  // namespace ddg
