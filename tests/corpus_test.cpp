// The corpus of broken and awkward inputs (tests/corpus/): each NAME.obj has NAME.expect, the exact
// outcome — the located error, or what was loaded (counts, undefined normals per scheme, warnings).
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

#include <gtest/gtest.h>

#include "normals.h"
#include "obj_io.h"

namespace ddg {
namespace {

std::string slurp(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// Adds a convex double pyramid over a regular n-gon (n + 2 vertices), every normal of it plainly
// defined.
void addBipyramid(PolygonSoup& soup, Index n) {
  const Index b = Index(soup.positions.size());
  for (Index k = 0; k < n; ++k)
    soup.positions.push_back(Vec3(std::cos(2 * std::numbers::pi * k / n), std::sin(2 * std::numbers::pi * k / n), 0.0));
  soup.positions.push_back(Vec3(0, 0, 1)), soup.positions.push_back(Vec3(0, 0, -1));
  for (Index k = 0; k < n; ++k)
    soup.addFace({b + k, b + (k + 1) % n, b + n}), soup.addFace({b + (k + 1) % n, b + k, b + n + 1});
}

// What reading `bytes` gives, as text; and no normal anywhere is NaN or of other than unit length.
std::string outcome(const std::string& bytes, const std::string& name) {
  std::ostringstream out;
  try {
    ObjReadReport report;
    const SurfaceMesh mesh = readObjFromBuffer(bytes, name, &report);
    out << "vertices " << mesh.nVertices() << "\nfaces " << mesh.nFaces() << "\n";
    const auto all = allVertexNormals(mesh);
    for (std::size_t s = 0; s < kSchemeCount; ++s) {
      for (Index v = 0; v < mesh.nVertices(); ++v) {
        const Vec3& n = all[s].normal[v];
        EXPECT_TRUE(std::isfinite(n.x) && std::isfinite(n.y) && std::isfinite(n.z)) << name << " vertex " << v;
        if (all[s].defined[v]) EXPECT_NEAR(std::sqrt(n.x * n.x + n.y * n.y + n.z * n.z), 1.0, 1e-12) << name;
        else
          EXPECT_EQ(n, Vec3(0.0)) << name;
      }
      // The per-vertex form gives the same answer, to the bit (a fuzzer finding).
      for (Index v = 0; v < mesh.nVertices(); ++v)
        EXPECT_EQ(vertexNormal(mesh, v, kSchemes[s]), all[s].at(v)) << name << " vertex " << v;
      if (const std::size_t u = all[s].countUndefined())
        out << "undefined " << schemeId(kSchemes[s]) << " " << u << "\n";
    }
    for (const auto& w : report.warnings) out << "warning: " << w << "\n";
    // The pass normalises four vertices at a time, each in its own lane (the lanes that need it again
    // by the one-vertex code), and the last few one by one: every vertex in every lane, beside
    // vertices that need nothing more, takes the same route, rare ones too, in every mask.
    for (Index r = 1; r < 4; ++r) {
      PolygonSoup shifted;
      addBipyramid(shifted, r + 2);  // r + 4 vertices before
      const Index first = Index(shifted.positions.size());
      const PolygonSoup own = mesh.soup();
      shifted.positions.insert(shifted.positions.end(), own.positions.begin(), own.positions.end());
      for (std::size_t f = 0; f + 1 < own.faceStart.size(); ++f) {
        std::vector<Index> face(own.faceVertices.begin() + own.faceStart[f],
                                own.faceVertices.begin() + own.faceStart[f + 1]);
        for (Index& v : face) v += first;
        shifted.addFace(face);
      }
      if (const Index after = (4 - shifted.positions.size() % 4) % 4)
        addBipyramid(shifted, after + 2);  // a multiple of four in all
      const SurfaceMesh m{shifted};
      const auto five = vertexNormalsOf(m, {kSchemes[0], kSchemes[1], kSchemes[2], kSchemes[3], kSchemes[4]});
      const auto six = allVertexNormals(m);
      for (std::size_t s = 0; s < kSchemeCount; ++s) {
        const auto one = vertexNormals(m, kSchemes[s]);
        for (Index v = 0; v < mesh.nVertices(); ++v) {
          EXPECT_EQ(one.at(v + first), all[s].at(v))
              << name << " alone, vertex " << v << " in lane " << (v + first) % 4 << ", " << schemeId(kSchemes[s]);
          EXPECT_EQ(six[s].at(v + first), all[s].at(v))
              << name << " vertex " << v << " in lane " << (v + first) % 4 << ", " << schemeId(kSchemes[s]);
          if (s < 5)
            EXPECT_EQ(five[s].at(v + first), all[s].at(v))
                << name << " the five, vertex " << v << " in lane " << (v + first) % 4 << ", " << schemeId(kSchemes[s]);
        }
      }
    }
  } catch (const InputError& e) {
    out << "error: " << e.what() << "\n";
  }
  return out.str();
}

TEST(Corpus, EveryFileHasItsExactOutcome) {
  std::size_t checked = 0;
  for (const auto& entry : std::filesystem::directory_iterator(NL_CORPUS)) {
    if (entry.path().extension() != ".obj") continue;
    const std::string name = entry.path().filename().string();
    auto expect = entry.path();
    expect.replace_extension(".expect");
    ASSERT_TRUE(std::filesystem::exists(expect)) << name << " has no .expect file; its outcome is:\n"
                                                 << outcome(slurp(entry.path()), name);
    EXPECT_EQ(outcome(slurp(entry.path()), name), slurp(expect)) << name;
    ++checked;
  }
  EXPECT_GE(checked, 19u);
}

TEST(Corpus, AHundredThousandGonLoadsAndItsNormalIsItsPlane) {
  const int n = 100000;
  std::string text;
  text.reserve(std::size_t(n) * 48);
  char line[96];
  for (int i = 0; i < n; ++i) {
    const double t = 2.0 * M_PI * i / n;
    std::snprintf(line, sizeof line, "v %.17g %.17g 1\n", std::cos(t), std::sin(t));
    text += line;
  }
  text += "f";
  for (int i = 1; i <= n; ++i) text += " " + std::to_string(i);
  text += "\n";
  const SurfaceMesh m = readObjFromBuffer(text, "gon.obj");
  ASSERT_EQ(m.faceDegree(0), Index(n));
  const auto all = allVertexNormals(m);
  for (Scheme s : {Scheme::EquallyWeighted, Scheme::AreaWeighted, Scheme::AngleWeighted})
    for (Index v = 0; v < m.nVertices(); v += 997) {
      ASSERT_TRUE(all[std::size_t(s)].defined[v]);
      EXPECT_NEAR(all[std::size_t(s)].normal[v].z, 1.0, 1e-12);
    }
}

TEST(Corpus, TenMillionVerticesAndNoFaceIsAnErrorNotAHang) {
  std::string text;
  text.reserve(10'000'000 * 8);
  for (int i = 0; i < 10'000'000; ++i) text += "v 0 0 0\n";
  EXPECT_EQ(outcome(text, "points.obj"), "error: points.obj: the mesh has no faces\n");
}

}  // namespace
}  // namespace ddg
