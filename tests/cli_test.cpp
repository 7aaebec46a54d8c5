// The normals-lab command line: outputs and exit codes.
#include <sys/wait.h>

#include <cstdio>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "normals.h"
#include "obj_io.h"
#include "shapes.h"

namespace ddg {
namespace {

struct CliRun {
  int status;
  std::string out, err;
};

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

std::string tempPath(const std::string& name) { return ::testing::TempDir() + "normals_lab_cli_" + name; }

CliRun run(const std::string& args) {
  const std::string out = tempPath("stdout"), err = tempPath("stderr");
  const std::string command = std::string(NL_CLI) + " " + args + " >" + out + " 2>" + err;
  const int raw = std::system(command.c_str());
  return CliRun{WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, slurp(out), slurp(err)};
}

std::string writeMesh(const std::string& name, const SurfaceMesh& m) {
  const std::string path = tempPath(name);
  writeObjFile(path, m);
  return path;
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

TEST(Cli, NormalsPrintsOneCsvRowPerVertexWithFullPrecision) {
  const SurfaceMesh m{icosphere(1)};
  const std::string path = writeMesh("sphere.obj", m);
  const CliRun r = run("normals " + path + " --scheme angle-weighted");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err, "");
  const auto rows = lines(r.out);
  ASSERT_EQ(rows.size(), m.nVertices() + 1);
  EXPECT_EQ(rows[0], "vertex,nx,ny,nz,defined");
  const VertexNormals expected = vertexNormals(readObj(path), Scheme::AngleWeighted);
  for (Index v = 0; v < m.nVertices(); ++v) {
    unsigned index = 0;
    int defined = -1;
    Vec3 n;
    ASSERT_EQ(std::sscanf(rows[v + 1].c_str(), "%u,%lf,%lf,%lf,%d", &index, &n.x, &n.y, &n.z, &defined), 5) << rows[v + 1];
    EXPECT_EQ(index, v);
    EXPECT_EQ(defined, 1);
    EXPECT_EQ(n, expected.normal[v]);  // 17 significant digits read back to the same double
  }
}

TEST(Cli, UndefinedNormalsPrintZerosAndZero) {
  const SurfaceMesh m{gridPlane(2, 2, /*quads=*/true)};
  const CliRun r = run("normals " + writeMesh("grid.obj", m) + " --scheme mean-curvature");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto rows = lines(r.out);
  ASSERT_EQ(rows.size(), 10u);
  EXPECT_EQ(rows[5], "4,0,0,0,0");  // the centre vertex of a flat 2 × 2 grid
  EXPECT_EQ(r.out.find("nan"), std::string::npos);
}

TEST(Cli, CompareReportsEveryPairAndUndefinedCounts) {
  const CliRun r = run("compare " + writeMesh("cube.obj", SurfaceMesh{cube(2, false, Diagonals::Random, 3)}));
  ASSERT_EQ(r.status, 0) << r.err;
  for (Scheme a : kSchemes)
    for (Scheme b : kSchemes)
      if (a < b) {
        const std::string pair = std::string(schemeId(a)) + " ";
        EXPECT_NE(r.out.find(pair), std::string::npos);
      }
  // The face centres of a 2 × 2-split cube face are flat: mean curvature is undefined at those 6.
  EXPECT_NE(r.out.find("mean-curvature             6"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("equally-weighted           0"), std::string::npos) << r.out;
  EXPECT_EQ(lines(r.out).size(), 2u + 1u + 15u + 2u + 6u);  // header, 15 pairs of 6 schemes, 6 undefined counts
}

TEST(Cli, ExportWritesVnLinesThatReadBack) {
  const SurfaceMesh m{icosphere(1)};
  const std::string in = writeMesh("in.obj", m), out = tempPath("out.obj");
  std::remove(out.c_str());
  const CliRun r = run("export " + in + " --scheme sphere-inscribed -o " + out);
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string text = slurp(out);
  EXPECT_NE(text.find("# vertex normals: sphere-inscribed; 0 undefined"), std::string::npos);
  std::size_t vn = 0;
  for (const auto& line : lines(text)) vn += line.rfind("vn ", 0) == 0;
  EXPECT_EQ(vn, m.nVertices());
  EXPECT_EQ(readObj(out).nFaces(), m.nFaces());
}

TEST(Cli, BadInputExitsOneWithOneLocatedLineAndNoOutputFile) {
  const std::string bad = tempPath("bad.obj"), out = tempPath("never.obj");
  std::ofstream(bad) << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n";
  std::remove(out.c_str());
  for (const std::string& args : {"normals " + bad + " --scheme area-weighted", "compare " + bad, "export " + bad + " --scheme area-weighted -o " + out}) {
    const CliRun r = run(args);
    EXPECT_EQ(r.status, 1) << args;
    EXPECT_EQ(r.err, "error: " + bad + ":4: face uses vertex 9, but there are only 3 vertices\n") << args;
    EXPECT_EQ(r.out, "") << args;
  }
  EXPECT_FALSE(std::ifstream(out).good());
  const CliRun missing = run("compare /nonexistent.obj");
  EXPECT_EQ(missing.status, 1);
  EXPECT_EQ(missing.err, "error: /nonexistent.obj: cannot open: No such file or directory\n");
}

TEST(Cli, UsageErrorsExitTwoWithTheUsage) {
  for (const std::string& args : {std::string(""), std::string("frobnicate x.obj"), std::string("normals x.obj"),
                                  std::string("normals x.obj --scheme gouraud"), std::string("export x.obj --scheme area-weighted"),
                                  std::string("compare"), std::string("compare a.obj b.obj"), std::string("compare x.obj --bogus")}) {
    const CliRun r = run(args);
    EXPECT_EQ(r.status, 2) << args;
    EXPECT_NE(r.err.find("usage: normals-lab"), std::string::npos) << args;
    EXPECT_EQ(r.out, "");
  }
  const CliRun help = run("--help");
  EXPECT_EQ(help.status, 0);
  EXPECT_NE(help.out.find("usage: normals-lab"), std::string::npos);
}

TEST(Cli, MissingMaterialLibraryWarnsOnStderrAndSucceeds) {
  const std::string path = tempPath("mtl.obj");
  std::ofstream(path) << "mtllib nowhere.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  const CliRun r = run("normals " + path + " --scheme equally-weighted");
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(r.err, "warning: " + path + ":1: material library 'nowhere.mtl' not found (materials are not used)\n");
  EXPECT_EQ(lines(r.out).size(), 4u);
}

}  // namespace
}  // namespace ddg
