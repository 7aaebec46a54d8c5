// normals-lab: the command line of Normals Lab, for instructors and scripts.

#include <cstdio>
#include <cstring>
#include <iostream>
#include <new>
#include <optional>
#include <string>
#include <vector>

#include "analysis.h"
#include "normals.h"
#include "obj_io.h"

namespace {

constexpr const char* kUsage =
    "usage: normals-lab COMMAND MESH.obj [options]\n"
    "  normals MESH.obj --scheme S         per-vertex normals as CSV (vertex,nx,ny,nz,defined)\n"
    "  compare MESH.obj                    angles between every pair of schemes, undefined counts\n"
    "  export  MESH.obj --scheme S -o OUT  the mesh with the scheme's normals as vn lines\n"
    "schemes: equally-weighted, area-weighted, angle-weighted, mean-curvature, sphere-inscribed\n";

struct UsageError {
  std::string message;
};

struct Arguments {
  std::string command, mesh, output;
  std::optional<ddg::Scheme> scheme;
};

Arguments parseArguments(int argc, char** argv) {
  Arguments a;
  std::vector<std::string> positional;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw UsageError{arg + " needs a value"};
      return argv[++i];
    };
    if (arg == "--scheme") {
      const std::string id = value();
      a.scheme = ddg::schemeFromId(id);
      if (!a.scheme) throw UsageError{"unknown scheme '" + id + "'"};
    } else if (arg == "-o" || arg == "--output") {
      a.output = value();
    } else if (arg.size() > 1 && arg[0] == '-') {
      throw UsageError{"unknown option '" + arg + "'"};
    } else {
      positional.push_back(arg);
    }
  }
  if (positional.empty()) throw UsageError{"no command"};
  a.command = positional[0];
  if (a.command != "normals" && a.command != "compare" && a.command != "export") throw UsageError{"unknown command '" + a.command + "'"};
  if (positional.size() != 2) throw UsageError{a.command + " takes one mesh file"};
  a.mesh = positional[1];
  if ((a.command == "normals" || a.command == "export") && !a.scheme) throw UsageError{a.command + " needs --scheme"};
  if (a.command == "export" && a.output.empty()) throw UsageError{"export needs -o OUT.obj"};
  if (a.command != "export" && !a.output.empty()) throw UsageError{"-o goes with export"};
  return a;
}

void printNormalsCsv(const ddg::VertexNormals& normals) {
  std::string out = "vertex,nx,ny,nz,defined\n";
  char row[128];
  for (std::size_t v = 0; v < normals.normal.size(); ++v) {
    if (normals.defined[v]) {
      const ddg::Vec3& n = normals.normal[v];
      std::snprintf(row, sizeof row, "%zu,%.17g,%.17g,%.17g,1\n", v, n.x, n.y, n.z);
    } else {
      std::snprintf(row, sizeof row, "%zu,0,0,0,0\n", v);
    }
    out += row;
  }
  std::fwrite(out.data(), 1, out.size(), stdout);
}

void printComparison(const std::string& path, const ddg::SurfaceMesh& mesh) {
  const auto all = ddg::allVertexNormals(mesh);
  std::printf("%s: %u vertices, %u faces\n\n", path.c_str(), mesh.nVertices(), mesh.nFaces());
  std::printf("%-18s %-18s %10s %10s %10s %9s\n", "scheme", "vs scheme", "mean deg", "p95 deg", "max deg", "compared");
  for (std::size_t a = 0; a < ddg::kSchemeCount; ++a)
    for (std::size_t b = a + 1; b < ddg::kSchemeCount; ++b) {
      const ddg::AngleStatistics s = ddg::angleStatistics(ddg::anglesBetween(all[a], all[b]));
      std::printf("%-18s %-18s %10.4f %10.4f %10.4f %9zu\n", std::string(ddg::schemeId(ddg::kSchemes[a])).c_str(),
                  std::string(ddg::schemeId(ddg::kSchemes[b])).c_str(), s.mean, s.p95, s.max, s.count);
    }
  std::printf("\n%-18s %9s\n", "scheme", "undefined");
  for (std::size_t a = 0; a < ddg::kSchemeCount; ++a)
    std::printf("%-18s %9zu\n", std::string(ddg::schemeId(ddg::kSchemes[a])).c_str(), all[a].countUndefined());
}

}  // namespace

int main(int argc, char** argv) {
  Arguments args;
  try {
    if (argc == 2 && (std::strcmp(argv[1], "--help") == 0 || std::strcmp(argv[1], "help") == 0)) {
      std::fputs(kUsage, stdout);
      return 0;
    }
    args = parseArguments(argc, argv);
  } catch (const UsageError& e) {
    std::fprintf(stderr, "normals-lab: %s\n%s", e.message.c_str(), kUsage);
    return 2;
  }
  try {
    ddg::ObjReadReport report;
    const ddg::SurfaceMesh mesh = ddg::readObj(args.mesh, &report);
    for (const auto& w : report.warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
    if (args.command == "normals") printNormalsCsv(ddg::vertexNormals(mesh, *args.scheme));
    else if (args.command == "compare") printComparison(args.mesh, mesh);
    else {
      const ddg::VertexNormals normals = ddg::vertexNormals(mesh, *args.scheme);
      const std::string comment = "vertex normals: " + std::string(ddg::schemeId(*args.scheme)) + "; " +
                                  std::to_string(normals.countUndefined()) + " undefined, written as 0 0 0";
      ddg::writeObjFile(args.output, mesh, &normals, comment);
    }
    if (std::fflush(stdout) != 0) {
      std::fprintf(stderr, "error: cannot write to standard output\n");
      return 1;
    }
    return 0;
  } catch (const ddg::InputError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "error: %s: not enough memory to read this mesh\n", args.mesh.c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s: %s\n", args.mesh.c_str(), e.what());
  }
  return 1;
}
