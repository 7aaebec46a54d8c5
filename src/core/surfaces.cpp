#include "surfaces.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <map>
#include <numbers>
#include <stdexcept>

#include <glm/geometric.hpp>

#include "geometry.h"
#include "random.h"
#include "shapes.h"
#include "tessellation.h"

namespace ddg {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr std::array<std::string_view, 6> kTessellationIds = {"regular",     "alternating", "random-flips",
                                                              "anisotropic", "fans",        "jitter"};

struct SurfacePoint {
  Vec3 p, n;
  double H, K;
};
using SurfaceMap = std::function<SurfacePoint(double u, double v)>;  // (u, v) ∈ [0, 1]²

void addPoint(ShapeMesh& m, const SurfacePoint& x, bool boundary) {
  m.soup.positions.push_back(x.p);
  m.exact.normal.push_back(x.n);
  m.exact.defined.push_back(1);
  m.meanCurvature.push_back(x.H);
  m.gaussCurvature.push_back(x.K);
  m.boundary.push_back(boundary ? 1 : 0);
}

// Cuts the nu × nv cells of a grid into triangles; id(i, j) is vertex (i, j), and (i, j), (i+1, j),
// (i+1, j+1), (i, j+1) run counter-clockwise seen from outside.
void triangulateGrid(PolygonSoup& s, int nu, int nv, Tessellation t, bool quads, Random& rng,
                     const std::function<Index(int, int)>& id) {
  auto quad = [&](int i, int j, bool alongAC) {
    const Index a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), d = id(i, j + 1);
    if (quads) {
      s.addFace({a, b, c, d});
    } else if (alongAC) {
      s.addFace({a, b, c});
      s.addFace({a, c, d});
    } else {
      s.addFace({a, b, d});
      s.addFace({b, c, d});
    }
  };
  if (t == Tessellation::Fans) {
    for (int j = 0; j + 1 < nv; j += 2)
      for (int i = 0; i + 1 < nu; i += 2) {
        const Index centre = id(i + 1, j + 1);
        const std::array<Index, 8> ring = {id(i, j),         id(i + 1, j),     id(i + 2, j), id(i + 2, j + 1),
                                           id(i + 2, j + 2), id(i + 1, j + 2), id(i, j + 2), id(i, j + 1)};
        for (int k = 0; k < 8; ++k) s.addFace({centre, ring[k], ring[(k + 1) % 8]});
      }
    // An odd last row or column of cells is split regularly.
    for (int j = 0; j < nv; ++j)
      for (int i = 0; i < nu; ++i)
        if (i >= nu - nu % 2 || j >= nv - nv % 2) quad(i, j, true);
    return;
  }
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i) {
      bool alongAC = true;
      if (t == Tessellation::Alternating) alongAC = (i + j) % 2 == 0;
      if (t == Tessellation::RandomFlips) alongAC = rng.coin();
      quad(i, j, alongAC);
    }
}

// How far a jittered vertex moves along each direction, at most: this much of its shorter cell side
// (in space, not in the parameters: near a sphere's poles the cells are narrow around), so that no
// triangle folds over or has a corner over 150° (tests/shape_catalogue_test.cpp).
constexpr double kJitter = 0.15;

// (u, v) moved within kJitter of its shorter cell side along u and along v, the sides measured
// across the vertex.
void jitter(const SurfaceMap& f, int nu, int nv, Random& rng, double& u, double& v) {
  const double hu = 0.5 / nu, hv = 0.5 / nv;
  const double along = glm::length(f(u + hu, v).p - f(u - hu, v).p),
               across = glm::length(f(u, v + hv).p - f(u, v - hv).p);
  const double side = std::min(along, across);
  const double du = rng.uniform(-kJitter, kJitter) * side, dv = rng.uniform(-kJitter, kJitter) * side;
  if (along > 0.0) u += du / (along * nu);
  if (across > 0.0) v += dv / (across * nv);
}

// A parameter grid of nu × nv cells over a map; periodic in u (closing the loop), optionally in v,
// or with poles at v = 0 and v = 1 (spheres), the pole caps fanned.
ShapeMesh meshSurface(const SurfaceMap& f, int nu, int nv, bool periodicU, bool periodicV, bool poles, Tessellation t,
                      bool quads, std::uint64_t seed) {
  if (t == Tessellation::Anisotropic) nu *= 4, nv = std::max(poles || periodicV ? 3 : 2, nv / 2);
  if (t == Tessellation::Fans) nu += nu % 2, nv += nv % 2;
  Random rng(seed);
  ShapeMesh m;
  const int cols = periodicU ? nu : nu + 1;
  const int j0 = poles ? 1 : 0, j1 = poles ? nv - 1 : (periodicV ? nv - 1 : nv);  // rows of vertices
  for (int j = j0; j <= j1; ++j)
    for (int i = 0; i < cols; ++i) {
      const bool boundary = (!periodicU && (i == 0 || i == nu)) || (!periodicV && !poles && (j == 0 || j == nv));
      double u = double(i) / nu, v = double(j) / nv;
      if (t == Tessellation::Jitter && !boundary) jitter(f, nu, nv, rng, u, v);
      addPoint(m, f(u, v), boundary);
    }
  const Index south = Index(m.soup.positions.size());
  if (poles) {
    addPoint(m, f(0.0, 0.0), false);
    addPoint(m, f(0.0, 1.0), false);
  }
  auto id = [&](int i, int j) -> Index {
    i = ((i % cols) + cols) % cols;
    if (periodicV) j %= nv;
    return Index((j - j0) * cols + i);
  };
  if (poles) {
    for (int i = 0; i < nu; ++i) m.soup.addFace({south, id(i + 1, 1), id(i, 1)});
    PolygonSoup& s = m.soup;
    triangulateGrid(s, nu, nv - 2, t, quads, rng, [&](int i, int j) { return id(i, j + 1); });
    for (int i = 0; i < nu; ++i) m.soup.addFace({id(i, nv - 1), id(i + 1, nv - 1), south + 1});
  } else {
    triangulateGrid(m.soup, nu, nv, t, quads, rng, id);
  }
  return m;
}

SurfacePoint spherePoint(double u, double v, const Vec3& axes) {
  const double theta = kPi * (1.0 - v), phi = 2.0 * kPi * u;  // v runs south to north: ∂u × ∂v outward
  const Vec3 s(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta));
  const Vec3 p = axes * s;
  const Vec3 g = p / (axes * axes);  // gradient of x²/a² + y²/b² + z²/c², halved
  const double h = glm::length(g), abc2 = axes.x * axes.x * axes.y * axes.y * axes.z * axes.z;
  const double H = (glm::dot(axes, axes) - glm::dot(p, p)) / (2.0 * abc2 * h * h * h);
  return {p, g / h, H, 1.0 / (abc2 * h * h * h * h)};
}

// Height field z = f(x, y) over [−1, 1]², with f's derivatives (fx, fy, fxx, fxy, fyy).
using HeightField = std::function<std::array<double, 6>(double x, double y)>;
SurfacePoint heightPoint(const HeightField& f, double u, double v) {
  const double x = 2.0 * u - 1.0, y = 2.0 * v - 1.0;
  const auto [z, fx, fy, fxx, fxy, fyy] = f(x, y);
  const double w2 = 1.0 + fx * fx + fy * fy, w = std::sqrt(w2);
  // With the upward normal, a cup (fxx, fyy > 0) bends toward the normal: H < 0 in our convention.
  const double H = -((1.0 + fy * fy) * fxx - 2.0 * fx * fy * fxy + (1.0 + fx * fx) * fyy) / (2.0 * w2 * w);
  return {Vec3(x, y, z), Vec3(-fx, -fy, 1.0) / w, H, (fxx * fyy - fxy * fxy) / (w2 * w2)};
}

ShapeMesh heightField(const HeightField& f, int n, Tessellation t, bool quads, std::uint64_t seed) {
  return meshSurface([&](double u, double v) { return heightPoint(f, u, v); }, n, n, false, false, false, t, quads,
                     seed);
}

// The cube [−1, 1]³: six n × n face grids sharing their edge vertices.
ShapeMesh cubeMesh(int n, Tessellation t, bool quads, std::uint64_t seed) {
  if (t == Tessellation::Fans) n += n % 2;
  ShapeMesh m;
  Random rng(seed);
  std::map<std::array<int, 3>, Index> ids;
  auto vertex = [&](const std::array<int, 3>& g) {
    auto [it, fresh] = ids.try_emplace(g, Index(m.soup.positions.size()));
    if (fresh) {
      Vec3 p(2.0 * g[0] / n - 1.0, 2.0 * g[1] / n - 1.0, 2.0 * g[2] / n - 1.0), normal(0.0);
      int onFaces = 0;
      for (int k = 0; k < 3; ++k)
        if (g[k] == 0 || g[k] == n) normal[k] = g[k] == 0 ? -1.0 : 1.0, ++onFaces;
      if (t == Tessellation::Jitter && onFaces == 1)  // face-interior vertices move within their face
        for (int k = 0; k < 3; ++k)
          if (normal[k] == 0.0) p[k] += rng.uniform(-kJitter, kJitter) * 2.0 / n;
      addPoint(m, {p, glm::normalize(normal), 0.0, 0.0}, false);
    }
    return it->second;
  };
  for (int axis = 0; axis < 3; ++axis)
    for (int side = 0; side < 2; ++side) {
      int u = (axis + 1) % 3, v = (axis + 2) % 3;
      if (side == 0) std::swap(u, v);  // keeps u × v outward
      triangulateGrid(m.soup, n, n, t, quads, rng, [&](int i, int j) {
        std::array<int, 3> g{};
        g[axis] = side * n;
        g[u] = i;
        g[v] = j;
        return vertex(g);
      });
    }
  return m;
}

// Schwarz's lantern: rings of the cylinder, each turned half a step from the last, joined by triangles
// whose apexes alternate up and down. Its area famously need not converge; its normals do.
ShapeMesh schwarzLantern(int n) {
  ShapeMesh m;
  const int around = n, rows = n;
  const double r = 0.5;
  for (int j = 0; j <= rows; ++j)
    for (int i = 0; i < around; ++i) {
      const double phi = 2.0 * kPi * (i + 0.5 * j) / around;
      addPoint(m,
               {Vec3(r * std::cos(phi), r * std::sin(phi), 2.0 * j / rows - 1.0),
                Vec3(std::cos(phi), std::sin(phi), 0.0), 0.5 / r, 0.0},
               j == 0 || j == rows);
    }
  auto id = [&](int i, int j) { return Index(j * around + ((i % around) + around) % around); };
  for (int j = 0; j < rows; ++j)
    for (int i = 0; i < around; ++i) {
      m.soup.addFace({id(i, j), id(i + 1, j), id(i, j + 1)});
      m.soup.addFace({id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return m;
}

ShapeMesh icosphereMesh(int level, Tessellation t, std::uint64_t seed) {
  ShapeMesh m;
  PolygonSoup s = t == Tessellation::Jitter ? jitteredIcosphere(level, seed) : icosphere(level);
  if (t == Tessellation::RandomFlips) flipRandomEdges(s, seed, s.nFaces() / 8);
  for (const Vec3& p : s.positions) addPoint(m, {p, glm::normalize(p), 1.0, 1.0}, false);
  m.soup.faceVertices = std::move(s.faceVertices);
  m.soup.faceStart = std::move(s.faceStart);
  return m;
}

// Construction keeps every face turning around the outward normal; this checks it, since a wrong
// orientation would silently flip every scheme.
void checkOrientation(const ShapeMesh& m, std::string_view shape) {
  double agree = 0.0;
  for (Index f = 0; f < m.soup.nFaces(); ++f) {
    std::vector<Vec3> polygon;
    for (Index k = m.soup.faceStart[f]; k < m.soup.faceStart[f + 1]; ++k)
      polygon.push_back(m.soup.positions[m.soup.faceVertices[k]]);
    agree += glm::dot(vectorArea(polygon), m.exact.normal[m.soup.faceVertices[m.soup.faceStart[f]]]);
  }
  if (!(agree > 0.0)) throw std::logic_error(std::string(shape) + ": faces are oriented against the exact normal");
}

}  // namespace

std::string_view tessellationId(Tessellation t) { return kTessellationIds[std::size_t(t)]; }
std::optional<Tessellation> tessellationFromId(std::string_view id) {
  for (Tessellation t : kTessellations)
    if (tessellationId(t) == id) return t;
  return std::nullopt;
}

std::vector<Tessellation> tessellationsOf(std::string_view shape) {
  using T = Tessellation;
  if (shape == "icosphere") return {T::Regular, T::RandomFlips, T::Jitter};
  if (shape == "cube") return {T::RandomFlips, T::Regular, T::Alternating, T::Fans, T::Jitter};
  if (shape == "schwarz-lantern") return {T::Regular};
  for (std::string_view id : kShapeIds)
    if (id == shape) return {T::Regular, T::Alternating, T::RandomFlips, T::Anisotropic, T::Fans, T::Jitter};
  return {};
}

int defaultResolution(std::string_view shape) {
  if (shape == "icosphere") return 3;
  if (shape == "cube") return 2;
  if (shape == "uv-sphere" || shape == "ellipsoid" || shape == "torus" || shape == "bump") return 16;
  return 8;
}

namespace {

// The shapes of a parametrised surface: the sphere, the ellipsoid, the torus, the cylinder.
ShapeMesh parametricShape(std::string_view shape, int n, Tessellation t, bool quads, std::uint64_t seed) {
  if (shape == "uv-sphere")
    return meshSurface([](double u, double v) { return spherePoint(u, v, Vec3(1.0)); }, 2 * n, n, true, false, true, t,
                       quads, seed);
  if (shape == "ellipsoid")
    return meshSurface([](double u, double v) { return spherePoint(u, v, Vec3(1.5, 1.0, 0.75)); }, 2 * n, n, true,
                       false, true, t, quads, seed);
  if (shape == "torus") {
    const double R = 1.0, r = 0.4;
    return meshSurface(
        [=](double u, double v) {
          const double a = 2 * kPi * u, b = 2 * kPi * v, ring = R + r * std::cos(b);
          return SurfacePoint{Vec3(ring * std::cos(a), ring * std::sin(a), r * std::sin(b)),
                              Vec3(std::cos(b) * std::cos(a), std::cos(b) * std::sin(a), std::sin(b)),
                              (R + 2 * r * std::cos(b)) / (2 * r * ring), std::cos(b) / (r * ring)};
        },
        2 * n, n, true, true, false, t, quads, seed);
  }
  const double r = 0.5;  // the cylinder
  return meshSurface(
      [=](double u, double v) {
        const double a = 2 * kPi * u;
        return SurfacePoint{Vec3(r * std::cos(a), r * std::sin(a), 2 * v - 1), Vec3(std::cos(a), std::sin(a), 0),
                            0.5 / r, 0.0};
      },
      2 * n, n, true, false, false, t, quads, seed);
}

// The height fields z = f(x, y), with f's first and second derivatives: the saddle, the monkey
// saddle, the bump, the plane.
ShapeMesh heightFieldShape(std::string_view shape, int n, Tessellation t, bool quads, std::uint64_t seed) {
  using Jet = std::array<double, 6>;  // f, f_x, f_y, f_xx, f_xy, f_yy
  if (shape == "saddle") {
    const double a = 0.5;
    return heightField(
        [=](double x, double y) { return Jet{a * (x * x - y * y), 2 * a * x, -2 * a * y, 2 * a, 0.0, -2 * a}; }, n, t,
        quads, seed);
  }
  if (shape == "monkey-saddle") {
    const double a = 0.3;
    return heightField(
        [=](double x, double y) {
          return Jet{a * (x * x * x - 3 * x * y * y),
                     3 * a * (x * x - y * y),
                     -6 * a * x * y,
                     6 * a * x,
                     -6 * a * y,
                     -6 * a * x};
        },
        n, t, quads, seed);
  }
  if (shape == "bump") {
    const double h = 0.5, s = 0.25;
    return heightField(
        [=](double x, double y) {
          const double f = h * std::exp(-(x * x + y * y) / s);
          return Jet{f,
                     -2 * x / s * f,
                     -2 * y / s * f,
                     (4 * x * x / (s * s) - 2 / s) * f,
                     4 * x * y / (s * s) * f,
                     (4 * y * y / (s * s) - 2 / s) * f};
        },
        n, t, quads, seed);
  }
  return heightField([](double, double) { return Jet{}; }, n, t, quads, seed);  // the plane
}

// The options as `shape` takes them: its tessellation, and its resolution; throws where it has no
// such tessellation, the resolution is too large, or quads do not go with them.
std::pair<Tessellation, int> checkedOptions(std::string_view shape, const ShapeOptions& options) {
  const auto supported = tessellationsOf(shape);
  if (supported.empty()) throw std::invalid_argument("unknown shape '" + std::string(shape) + "'");
  const Tessellation t = options.tessellation.value_or(supported.front());
  if (std::find(supported.begin(), supported.end(), t) == supported.end())
    throw std::invalid_argument("shape '" + std::string(shape) + "' has no tessellation '" +
                                std::string(tessellationId(t)) + "'");
  const int n = options.resolution > 0 ? options.resolution : defaultResolution(shape);
  if (n > (shape == "icosphere" ? 9 : 4096))
    throw std::invalid_argument("resolution " + std::to_string(n) + " is too large for " + std::string(shape));
  if (options.quads &&
      ((t != Tessellation::Regular && t != Tessellation::Jitter) || shape == "icosphere" || shape == "schwarz-lantern"))
    throw std::invalid_argument("quads go with the regular and jitter tessellations of grid shapes, not " +
                                std::string(shape) + " " + std::string(tessellationId(t)));
  return {t, n};
}

}  // namespace

bool keepsVertices(std::string_view shape, Tessellation t, int resolution) {
  using T = Tessellation;
  if (t == T::Regular || t == T::Alternating || t == T::RandomFlips) return true;
  return t == T::Fans && shape != "cube" && resolution % 2 == 0;
}

ShapeMesh makeShape(std::string_view shape, const ShapeOptions& options) {
  const auto [t, n] = checkedOptions(shape, options);
  const std::uint64_t seed = options.seed;
  const bool quads = options.quads;
  ShapeMesh m;
  if (shape == "uv-sphere" || shape == "ellipsoid" || shape == "torus" || shape == "cylinder")
    m = parametricShape(shape, n, t, quads, seed);
  else if (shape == "saddle" || shape == "monkey-saddle" || shape == "bump" || shape == "plane")
    m = heightFieldShape(shape, n, t, quads, seed);
  else if (shape == "icosphere")
    m = icosphereMesh(n, t, seed);
  else if (shape == "cube")
    m = cubeMesh(n, t, quads, seed);
  else
    m = schwarzLantern(n);
  checkOrientation(m, shape);
  return m;
}

}  // namespace ddg
