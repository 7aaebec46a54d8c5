// normals-lab: the command line of Normals Lab, for instructors and scripts.

#include <cstdio>
#include <cstring>
#include <iostream>
#include <new>
#include <optional>
#include <string>
#include <vector>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "analysis.h"
#include "bench.h"
#include "normals.h"
#include "obj_io.h"
#include "study.h"
#include "surfaces.h"

namespace {

constexpr const char* kUsage =
    "usage: normals-lab COMMAND MESH.obj [options]\n"
    "  normals MESH.obj --scheme S         per-vertex normals as CSV (vertex,nx,ny,nz,defined)\n"
    "  compare MESH.obj                    angles between every pair of schemes, undefined counts\n"
    "  compare MESH.obj --against OTHER.obj  per scheme, angles between the two meshes' normals\n"
    "                                      (same vertices, another triangulation)\n"
    "  export  MESH.obj --scheme S -o OUT  the mesh with the scheme's normals as vn lines\n"
    "  generate SHAPE [--resolution N] [--tessellation T] [--seed S] [--quads] -o OUT.obj\n"
    "                                      a procedural surface, with its exact normals as vn lines\n"
    "  study SHAPE [--tessellation T] [--levels L] [--csv]\n"
    "                                      each scheme's error against the exact normal under refinement\n"
    "  study --all [--csv]                 the comparison over every shape and tessellation\n"
    "  bench MESH.obj [--threads N] [--repeat R]\n"
    "                                      median milliseconds of each scheme, the five in one call, the\n"
    "                                      six (and Gauss curvature, as the app) and a local update, as JSON\n"
    "shapes: uv-sphere, icosphere, ellipsoid, torus, cylinder, saddle, monkey-saddle, bump, plane, cube,\n"
    "        schwarz-lantern\n"
    "tessellations: regular, alternating, random-flips, anisotropic, fans, jitter\n"
    "schemes: equally-weighted, area-weighted, angle-weighted, mean-curvature, sphere-inscribed, gauss-curvature\n";

struct UsageError {
  std::string message;
};

struct Arguments {
  std::string command, mesh, output, against;
  std::optional<ddg::Scheme> scheme;
  ddg::ShapeOptions shape;
  int levels = 5, threads = 1, repeat = 9;
  bool csv = false, all = false;
};

int integer(const std::string& option, const std::string& text, long long lo, long long hi) {
  char* end = nullptr;
  const long long v = std::strtoll(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || v < lo || v > hi)
    throw UsageError{option + " takes a whole number from " + std::to_string(lo) + " to " + std::to_string(hi) +
                     ", not '" + text + "'"};
  return int(v);
}

// One option (argv[i], its value argv[i + 1] where it takes one) into `a`; false where it is none.
bool parseOption(int argc, char** argv, int& i, Arguments& a) {
  const std::string arg = argv[i];
  auto value = [&]() -> std::string {
    if (i + 1 >= argc) throw UsageError{arg + " needs a value"};
    return argv[++i];
  };
  if (arg == "--scheme") {
    const std::string id = value();
    a.scheme = ddg::schemeFromId(id);
    if (!a.scheme) throw UsageError{"unknown scheme '" + id + "'"};
  } else if (arg == "--tessellation") {
    const std::string id = value();
    a.shape.tessellation = ddg::tessellationFromId(id);
    if (!a.shape.tessellation) throw UsageError{"unknown tessellation '" + id + "'"};
  } else if (arg == "-o" || arg == "--output") {
    a.output = value();
  } else if (arg == "--against") {
    a.against = value();
  } else if (arg == "--resolution") {
    a.shape.resolution = integer(arg, value(), 1, 4096);
  } else if (arg == "--seed") {
    a.shape.seed = std::uint64_t(integer(arg, value(), 0, 2147483647));
  } else if (arg == "--threads") {
    a.threads = integer(arg, value(), 1, 64);
  } else if (arg == "--repeat") {
    a.repeat = integer(arg, value(), 1, 1000);
  } else if (arg == "--levels") {
    a.levels = integer(arg, value(), 2, 8);
  } else if (arg == "--csv") {
    a.csv = true;
  } else if (arg == "--quads") {
    a.shape.quads = true;
  } else if (arg == "--all") {
    a.all = true;
  } else {
    return false;
  }
  return true;
}

// The command and its mesh or shape from the words that are no option, and the options checked
// against the command.
void checkCommand(const std::vector<std::string>& positional, Arguments& a) {
  if (positional.empty()) throw UsageError{"no command"};
  a.command = positional[0];
  const bool meshCommand =
      a.command == "normals" || a.command == "compare" || a.command == "export" || a.command == "bench";
  if (!meshCommand && a.command != "generate" && a.command != "study")
    throw UsageError{"unknown command '" + a.command + "'"};
  if (a.command == "study" && a.all) {
    if (positional.size() != 1) throw UsageError{"study --all takes no shape"};
  } else if (positional.size() != 2) {
    throw UsageError{a.command + (meshCommand ? " takes one mesh file" : " takes one shape")};
  } else {
    a.mesh = positional[1];
  }
  if (!meshCommand && !a.all && ddg::tessellationsOf(a.mesh).empty())
    throw UsageError{"unknown shape '" + a.mesh + "'"};
  if ((a.command == "normals" || a.command == "export") && !a.scheme) throw UsageError{a.command + " needs --scheme"};
  if ((a.command == "export" || a.command == "generate") && a.output.empty())
    throw UsageError{a.command + " needs -o OUT.obj"};
  if (a.command != "export" && a.command != "generate" && !a.output.empty())
    throw UsageError{"-o goes with export and generate"};
  if (a.command != "compare" && !a.against.empty()) throw UsageError{"--against goes with compare"};
}

Arguments parseArguments(int argc, char** argv) {
  Arguments a;
  std::vector<std::string> positional;
  for (int i = 1; i < argc; ++i) {
    if (parseOption(argc, argv, i, a)) continue;
    const std::string arg = argv[i];
    if (arg.size() > 1 && arg[0] == '-') throw UsageError{"unknown option '" + arg + "'"};
    positional.push_back(arg);
  }
  checkCommand(positional, a);
  return a;
}

void printNormalsCsv(const ddg::VertexNormals& normals) {
  const std::string out = ddg::normalsCsv(normals);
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

// Tessellation dependence: the same scheme on two triangulations of the same vertices.
void printAgainst(const std::string& path, const ddg::SurfaceMesh& a, const std::string& otherPath,
                  const ddg::SurfaceMesh& b) {
  if (a.nVertices() != b.nVertices())
    throw ddg::InputError(
        otherPath, 0,
        "has " + std::to_string(b.nVertices()) + " vertices, " + path + " has " + std::to_string(a.nVertices()));
  std::size_t moved = 0;
  for (ddg::Index v = 0; v < a.nVertices(); ++v) moved += a.position(v) != b.position(v);
  const auto na = ddg::allVertexNormals(a), nb = ddg::allVertexNormals(b);
  std::printf("%s against %s: %u vertices (%zu at other positions), %u and %u faces\n\n", path.c_str(),
              otherPath.c_str(), a.nVertices(), moved, a.nFaces(), b.nFaces());
  std::printf("%-18s %10s %10s %10s %9s\n", "scheme", "mean deg", "p95 deg", "max deg", "compared");
  for (std::size_t s = 0; s < ddg::kSchemeCount; ++s) {
    const ddg::AngleStatistics st = ddg::angleStatistics(ddg::anglesBetween(na[s], nb[s]));
    std::printf("%-18s %10.4f %10.4f %10.4f %9zu\n", std::string(ddg::schemeId(ddg::kSchemes[s])).c_str(), st.mean,
                st.p95, st.max, st.count);
  }
}

std::string number(double x) {
  if (std::isnan(x)) return "n/a";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", x);
  return buf;
}

// A table as Markdown (aligned pipes) or CSV.
void printTable(const std::vector<std::vector<std::string>>& rows, bool csv) {
  if (csv) {
    for (const auto& row : rows) {
      for (std::size_t c = 0; c < row.size(); ++c) std::printf("%s%s", c ? "," : "", row[c].c_str());
      std::printf("\n");
    }
    return;
  }
  std::vector<std::size_t> width(rows[0].size(), 3);
  for (const auto& row : rows)
    for (std::size_t c = 0; c < row.size(); ++c) width[c] = std::max(width[c], row[c].size());
  auto line = [&](const std::vector<std::string>& row) {
    std::printf("|");
    for (std::size_t c = 0; c < row.size(); ++c) std::printf(" %*s |", int(width[c]), row[c].c_str());
    std::printf("\n");
  };
  line(rows[0]);
  std::printf("|");
  for (std::size_t c = 0; c < width.size(); ++c) std::printf(" %s: |", std::string(width[c] - 1, '-').c_str());
  std::printf("\n");
  for (std::size_t r = 1; r < rows.size(); ++r) line(rows[r]);
}

std::vector<std::string> schemeHeader(std::vector<std::string> first) {
  for (ddg::Scheme s : ddg::kSchemes) first.emplace_back(ddg::schemeId(s));
  return first;
}

void printStudy(const ddg::Study& study, bool csv) {
  if (!csv)
    std::printf(
        "%s, tessellation %s: RMS angle (degrees) to the exact normal at interior vertices, and the fitted order\n\n",
        study.shape.c_str(), std::string(ddg::tessellationId(study.tessellation)).c_str());
  std::vector<std::vector<std::string>> rows = {schemeHeader({"resolution", "vertices", "h"})};
  for (const auto& level : study.levels) {
    std::vector<std::string> row = {std::to_string(level.resolution), std::to_string(level.vertices),
                                    number(level.meanEdge)};
    for (const auto& e : level.error) row.push_back(e.count ? number(e.rms) : "n/a");
    rows.push_back(row);
  }
  std::vector<std::string> order = {"order", "", ""};
  for (double o : study.order) order.push_back(number(o));
  rows.push_back(order);
  printTable(rows, csv);
}

void printAllStudies(bool csv) {
  if (!csv)
    std::printf(
        "RMS angle (degrees) to the exact normal at the finest of 5 levels, with the fitted order in parentheses;\n"
        "n/a: no vertex to compare (mean/Gauss curvature where it vanishes) or exact (below 1e-9 degrees)\n\n");
  std::vector<std::vector<std::string>> rows = {schemeHeader({"shape", "tessellation", "vertices"})};
  for (std::string_view shape : ddg::kShapeIds)
    for (ddg::Tessellation t : ddg::tessellationsOf(shape)) {
      const ddg::Study study = ddg::convergenceStudy(shape, t);
      const ddg::StudyLevel& finest = study.levels.back();
      std::vector<std::string> row = {std::string(shape), std::string(ddg::tessellationId(t)),
                                      std::to_string(finest.vertices)};
      for (std::size_t s = 0; s < ddg::kSchemeCount; ++s) {
        const auto& e = finest.error[s];
        if (csv) row.push_back(e.count ? number(e.rms) + " " + number(study.order[s]) : "n/a");
        else
          row.push_back(e.count ? number(e.rms) + " (" + number(study.order[s]) + ")" : "n/a");
      }
      rows.push_back(row);
    }
  printTable(rows, csv);
}

std::string generateCommandLine(const Arguments& a) {
  const ddg::Tessellation t = a.shape.tessellation.value_or(ddg::tessellationsOf(a.mesh).front());
  return "normals-lab generate " + a.mesh + " --resolution " +
         std::to_string(a.shape.resolution ? a.shape.resolution : ddg::defaultResolution(a.mesh)) + " --tessellation " +
         std::string(ddg::tessellationId(t)) + " --seed " + std::to_string(a.shape.seed) +
         (a.shape.quads ? " --quads" : "");
}

// study and generate, which read no mesh: the exit code.
int runShapeCommand(const Arguments& args) {
  try {
    if (args.command == "study" && args.all) printAllStudies(args.csv);
    else if (args.command == "study")
      printStudy(
          ddg::convergenceStudy(args.mesh, args.shape.tessellation.value_or(ddg::tessellationsOf(args.mesh).front()),
                                args.levels, args.shape.seed),
          args.csv);
    else {
      const ddg::ShapeMesh shape = ddg::makeShape(args.mesh, args.shape);
      const ddg::SurfaceMesh mesh{shape.soup};
      ddg::writeObjFile(args.output, mesh, &shape.exact, generateCommandLine(args) + "; vn: the exact normals");
    }
    std::fflush(stdout);
    return 0;
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "normals-lab: %s\n%s", e.what(), kUsage);
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
}

// The commands on a mesh read from its file: the exit code.
int runMeshCommand(const Arguments& args) {
  try {
    ddg::ObjReadReport report;
    ddg::SurfaceMesh mesh = ddg::readObj(args.mesh, &report);
    for (const auto& w : report.warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
    if (args.command == "normals") printNormalsCsv(ddg::vertexNormals(mesh, *args.scheme));
    else if (args.command == "bench") {
      ddg::NormalsWorkspace workspace;
      std::array<ddg::VertexNormals, ddg::kSchemeCount> normals;
      std::printf("%s\n", ddg::benchJson(mesh, unsigned(args.threads), args.repeat, workspace, normals).c_str());
    } else if (args.command == "compare" && !args.against.empty()) {
      const ddg::SurfaceMesh other = ddg::readObj(args.against, &report);
      printAgainst(args.mesh, mesh, args.against, other);
    } else if (args.command == "compare")
      printComparison(args.mesh, mesh);
    else {
      const ddg::VertexNormals normals = ddg::vertexNormals(mesh, *args.scheme);
      ddg::writeObjFile(args.output, mesh, &normals, ddg::exportComment(*args.scheme, normals));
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
  return args.command == "study" || args.command == "generate" ? runShapeCommand(args) : runMeshCommand(args);
}
