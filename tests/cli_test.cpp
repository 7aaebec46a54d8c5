// The normals-lab command line: outputs and exit codes.
#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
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
    ASSERT_EQ(std::sscanf(rows[v + 1].c_str(), "%u,%lf,%lf,%lf,%d", &index, &n.x, &n.y, &n.z, &defined), 5)
        << rows[v + 1];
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
  for (const std::string& args : {"normals " + bad + " --scheme area-weighted", "compare " + bad,
                                  "export " + bad + " --scheme area-weighted -o " + out}) {
    const CliRun r = run(args);
    EXPECT_EQ(r.status, 1) << args;
    EXPECT_EQ(r.err, "error: " + bad + ":4: face uses vertex 9, but there are only 3 vertices\n") << args;
    EXPECT_EQ(r.out, "") << args;
  }
  EXPECT_FALSE(std::ifstream(out).good());
  const CliRun missing = run("compare /nonexistent.obj");
  EXPECT_EQ(missing.status, 1);
  EXPECT_EQ(missing.err, "error: /nonexistent.obj: cannot open: No such file or directory\n");
  const CliRun directory = run("normals / --scheme area-weighted");
  EXPECT_EQ(directory.status, 1);
  EXPECT_EQ(directory.err, "error: /: is a directory, not an OBJ file\n");
}

TEST(Cli, UsageErrorsExitTwoWithTheUsage) {
  for (const std::string& args :
       {std::string(""), std::string("frobnicate x.obj"), std::string("normals x.obj"),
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

TEST(Cli, BenchPrintsOneJsonObjectWithEveryMeasurement) {
  const CliRun r = run("bench " + writeMesh("bench.obj", SurfaceMesh{icosphere(2)}) + " --repeat 3");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out.rfind("{\"vertices\":162,\"faces\":320,\"threads\":1,\"ms\":{", 0), 0u) << r.out;
  for (const char* key : {"plain-loop", "equally-weighted", "area-weighted", "angle-weighted", "mean-curvature",
                          "sphere-inscribed", "all", "six", "local-update"}) {
    const auto at = r.out.find(std::string("\"") + key + "\":");
    ASSERT_NE(at, std::string::npos) << key;
    EXPECT_GT(std::atof(r.out.c_str() + at + std::strlen(key) + 3), 0.0) << key;
  }
  EXPECT_EQ(lines(r.out).size(), 1u);
  const CliRun two = run("bench " + writeMesh("bench.obj", SurfaceMesh{icosphere(2)}) + " --repeat 1 --threads 2");
  ASSERT_EQ(two.status, 0) << two.err;
  EXPECT_NE(two.out.find("\"threads\":2,"), std::string::npos) << two.out;
  EXPECT_EQ(run("bench x.obj --threads 0").status, 2);
}

TEST(Cli, ShippedMeshesAreWhatTheGeneratorWrites) {
  // Each shipped file names its own command on its second line; running it again gives the same bytes.
  std::size_t checked = 0;
  for (const auto& entry : std::filesystem::directory_iterator(NL_MESHES)) {
    if (entry.path().extension() != ".obj") continue;
    const std::string shipped = slurp(entry.path().string());
    const auto header = lines(shipped);
    ASSERT_GE(header.size(), 2u);
    const std::string prefix = "# normals-lab generate ", suffix = "; vn: the exact normals";
    ASSERT_EQ(header[1].rfind(prefix, 0), 0u) << entry.path();
    ASSERT_NE(header[1].find(suffix), std::string::npos) << entry.path();
    const std::string args = header[1].substr(prefix.size(), header[1].size() - prefix.size() - suffix.size());
    const std::string out = tempPath("regenerated.obj");
    const CliRun r = run("generate " + args + " -o " + out);
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_TRUE(slurp(out) == shipped) << entry.path() << " differs from: normals-lab generate " << args;
    ++checked;
  }
  EXPECT_GE(checked, 10u);
}

TEST(Cli, GenerateWritesAValidMeshWithExactNormalsAndDefaultsForEveryShape) {
  for (const char* shape : {"uv-sphere", "icosphere", "ellipsoid", "torus", "cylinder", "saddle", "monkey-saddle",
                            "bump", "plane", "cube", "schwarz-lantern"}) {
    const std::string out = tempPath(std::string(shape) + ".obj");
    const CliRun r = run(std::string("generate ") + shape + " -o " + out);
    ASSERT_EQ(r.status, 0) << shape << ": " << r.err;
    EXPECT_GT(readObj(out).nFaces(), 0u) << shape;
  }
  ASSERT_EQ(run("generate cube -o " + tempPath("cube-default.obj")).status, 0);
  EXPECT_EQ(lines(slurp(tempPath("cube-default.obj")))[1],
            "# normals-lab generate cube --resolution 2 --tessellation random-flips --seed 1; vn: the exact normals");
  EXPECT_EQ(run("generate klein-bottle -o x.obj").status, 2);
  EXPECT_EQ(run("generate icosphere --tessellation fans -o x.obj").status, 2);
  EXPECT_EQ(run("generate torus --resolution 0 -o x.obj").status, 2);
  EXPECT_EQ(run("generate torus").status, 2);
}

TEST(Cli, StudyPrintsAMarkdownTableOrCsvWithFittedOrders) {
  const CliRun md = run("study torus --tessellation regular");
  ASSERT_EQ(md.status, 0) << md.err;
  const auto rows = lines(md.out);
  ASSERT_EQ(rows.size(), 2u + 2u + 5u + 1u);  // title, blank, header, rule, 5 levels, order
  EXPECT_NE(rows[2].find("| resolution | vertices |"), std::string::npos);
  EXPECT_EQ(rows.back().rfind("|      order |", 0), 0u) << rows.back();
  const CliRun csv = run("study cylinder --tessellation random-flips --csv --levels 3");
  ASSERT_EQ(csv.status, 0) << csv.err;
  const auto crows = lines(csv.out);
  ASSERT_EQ(crows.size(), 1u + 3u + 1u);
  EXPECT_EQ(crows[0],
            "resolution,vertices,h,equally-weighted,area-weighted,angle-weighted,mean-curvature,sphere-inscribed,gauss-"
            "curvature");
  EXPECT_EQ(run("study klein-bottle").status, 2);
}

TEST(Cli, CompareAgainstMeasuresTessellationDependence) {
  const std::string a = tempPath("cyl-a.obj"), b = tempPath("cyl-b.obj");
  ASSERT_EQ(run("generate cylinder --tessellation regular -o " + a).status, 0);
  ASSERT_EQ(run("generate cylinder --tessellation random-flips -o " + b).status, 0);
  const CliRun r = run("compare " + a + " --against " + b);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("(0 at other positions)"), std::string::npos);
  EXPECT_NE(r.out.find("angle-weighted         0.0000     0.0000     0.0000"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("equally-weighted       0.0000"), std::string::npos) << r.out;
  const std::string other = tempPath("ico.obj");
  ASSERT_EQ(run("generate icosphere -o " + other).status, 0);
  EXPECT_EQ(run("compare " + a + " --against " + other).status, 1);
}

}  // namespace
}  // namespace ddg
