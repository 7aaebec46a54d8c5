#include "mesh_id.h"

#include <algorithm>
#include <climits>
#include <cstdio>

#include "exercises.h"
#include "fingerprint.h"
#include "text.h"

namespace lab {
namespace {

template <class... F>
struct Overloaded : F... {
  using F::operator()...;
};
template <class... F>
Overloaded(F...) -> Overloaded<F...>;

// obj:FINGERPRINT:NAME (NAME percent-encoded), or obj:NAME in links from before fingerprints.
OpenedFileBase openedFileFromText(const std::string& base) {
  const auto fields = split(base, ':');
  const bool fingerprinted = fields.size() == 3 && fields[1].size() == 16 &&
                             fields[1].find_first_not_of("0123456789abcdef") == std::string::npos;
  if (fingerprinted) return {fields[1], percentDecoded(fields[2])};
  return {std::string(), base.substr(std::min<std::size_t>(4, base.size()))};
}

std::optional<ProceduralBase> proceduralFromText(const std::string& base) {
  const auto p = split(base, ':');
  if (p.empty() || ddg::tessellationsOf(p[0]).empty()) return std::nullopt;
  ProceduralBase out;
  out.shape = p[0];
  const long long resolution = p.size() > 1 ? clampedInteger(p[1], INT_MIN, INT_MAX) : 0;
  out.resolution = resolution > 0 ? int(resolution) : ddg::defaultResolution(p[0]);
  const auto named = p.size() > 2 ? ddg::tessellationFromId(p[2]) : std::nullopt;
  out.tessellation = named.value_or(ddg::tessellationsOf(p[0]).front());
  out.seed = p.size() > 3 ? std::uint64_t(clampedInteger(p[3], 0, INT_MAX)) : 1;
  out.quads = p.size() > 4 && p[4] == "quads";
  return out;
}

// scene:ID opens a scene with levels at its default one; scene:ID:LEVEL at LEVEL, 0 to its maxLevel.
std::optional<MeshBase> sceneFromText(const Scene& scene, const std::vector<std::string>& p, std::string* why) {
  if (p.size() == 2) return SceneBase{scene.id, scene.defaultLevel};
  const bool number = p.size() == 3 && !p[2].empty() && p[2].size() <= 2 &&
                      std::all_of(p[2].begin(), p[2].end(), [](char c) { return c >= '0' && c <= '9'; });
  const int level = number ? std::stoi(p[2]) : -1;
  if (scene.maxLevel > 0 && level >= 0 && level <= scene.maxLevel) return SceneBase{scene.id, level};
  if (why)
    *why = "scene:" + std::string(scene.id) +
           (scene.maxLevel > 0 ? " takes a level from 0 to " + std::to_string(scene.maxLevel) : " takes no level");
  return std::nullopt;
}

std::optional<MeshBase> baseFromText(const std::string& base, std::string* why) {
  if (base.rfind("obj:", 0) == 0) {
    OpenedFileBase file = openedFileFromText(base);
    if (!file.name.empty()) return file;
    if (why) *why = "names no file";
    return std::nullopt;
  }
  if (base.rfind("file:", 0) == 0) return ShippedBase{base.substr(5)};
  const auto p = split(base, ':');
  if (p.size() >= 2 && p[0] == "scene" && findScene(p[1])) return sceneFromText(*findScene(p[1]), p, why);
  if (auto procedural = proceduralFromText(base)) return *procedural;
  if (why) {
    std::string shapes, scenes;
    for (std::string_view shape : ddg::kShapeIds) shapes += (shapes.empty() ? "" : ", ") + std::string(shape);
    for (const Scene& scene : kScenes) scenes += (scenes.empty() ? "scene:" : ", scene:") + std::string(scene.id);
    *why = "the shapes are " + shapes + " (SHAPE:RESOLUTION:TESSELLATION:SEED), the exercise scenes " + scenes;
  }
  return std::nullopt;
}

}  // namespace

std::optional<Edit> parseEdit(std::string_view text) {
  const auto p = split(text, ':');
  if (p.empty()) return std::nullopt;
  if (p.size() == 5 && p[0] == "move" && leadingUnsigned(p[1]) >= 1)
    return MoveEdit{leadingUnsigned(p[1]) - 1, Vec3(leadingNumber(p[2]), leadingNumber(p[3]), leadingNumber(p[4]))};
  if (p.size() == 3 && (p[0] == "flips" || p[0] == "pflips"))
    return RandomFlipsEdit{leadingUnsigned(p[1]), leadingUnsigned(p[2]), p[0] == "pflips"};
  if (p.size() == 2 && p[0] == "flip") {
    const auto ab = split(p[1], '-');
    if (ab.size() == 2 && leadingUnsigned(ab[0]) >= 1 && leadingUnsigned(ab[1]) >= 1)
      return FlipEdit{leadingUnsigned(ab[0]) - 1, leadingUnsigned(ab[1]) - 1};
  }
  if (p.size() == 5 && p[0] == "region" && (p[3] == "delaunay" || p[3] == "random") && leadingUnsigned(p[1]) >= 1) {
    const auto how = p[3] == "delaunay" ? ddg::RegionTriangulation::Delaunay : ddg::RegionTriangulation::Random;
    return RegionEdit{leadingUnsigned(p[1]) - 1,
                      int(std::min<unsigned long long>(leadingUnsigned(p[2]), kMaxRegionRings)), how,
                      leadingUnsigned(p[4])};
  }
  return std::nullopt;
}

ParsedMeshId parseEdits(std::string_view text) {
  const auto parts = split(text, '+');
  ParsedMeshId out;
  for (std::size_t i = 1; i < parts.size(); ++i) {
    auto edit = parseEdit(parts[i]);
    if (!edit) {
      out.badEdit = parts[i];
      break;
    }
    out.id.edits.push_back(*edit);
    out.editTexts.push_back(parts[i]);
  }
  return out;
}

std::optional<ParsedMeshId> parseMeshId(std::string_view text, std::string* why) {
  // A shipped file's name runs to the first '+', as every base does.
  const auto base = baseFromText(std::string(text.substr(0, std::min(text.find('+'), text.size()))), why);
  if (!base) return std::nullopt;
  ParsedMeshId out = parseEdits(text);
  out.id.base = *base;
  return out;
}

std::string formatBase(const MeshBase& base) {
  return std::visit(Overloaded{[](const ProceduralBase& b) {
                                 return b.shape + ":" + std::to_string(b.resolution) + ":" +
                                        std::string(ddg::tessellationId(b.tessellation)) + ":" +
                                        std::to_string(b.seed) + (b.quads ? ":quads" : "");
                               },
                               [](const SceneBase& b) {
                                 const Scene* scene = findScene(b.id);
                                 return "scene:" + b.id +
                                        (scene && scene->maxLevel > 0 ? ":" + std::to_string(b.level) : "");
                               },
                               [](const ShippedBase& b) { return "file:" + b.name; },
                               [](const OpenedFileBase& b) {
                                 return b.fingerprint.empty() ? "obj:" + b.name
                                                              : "obj:" + b.fingerprint + ":" + percentEncoded(b.name);
                               }},
                    base);
}

std::string formatEdit(const Edit& edit) {
  auto n = [](std::uint64_t x) { return std::to_string(x); };
  return std::visit(Overloaded{[&](const MoveEdit& e) {
                                 // 17 digits, the same bits read back; an exponent's '+' would end the edit.
                                 std::string text = "move:" + n(e.vertex + 1) + ":" + exactNumber(e.position.x) + ":" +
                                                    exactNumber(e.position.y) + ":" + exactNumber(e.position.z);
                                 text.erase(std::remove(text.begin(), text.end(), '+'), text.end());
                                 return text;
                               },
                               [&](const RandomFlipsEdit& e) {
                                 return (e.keepSurface ? "pflips:" : "flips:") + n(e.seed) + ":" + n(e.count);
                               },
                               [&](const FlipEdit& e) { return "flip:" + n(e.a + 1) + "-" + n(e.b + 1); },
                               [&](const RegionEdit& e) {
                                 return "region:" + n(e.face + 1) + ":" + std::to_string(e.rings) + ":" +
                                        (e.how == ddg::RegionTriangulation::Delaunay ? "delaunay" : "random") + ":" +
                                        n(e.seed);
                               }},
                    edit);
}

std::string formatMeshId(const MeshId& id) {
  std::string text = formatBase(id.base);
  for (const Edit& edit : id.edits) text.append(1, '+').append(formatEdit(edit));
  return text;
}

std::string counted(std::size_t n, const char* one, const char* many) {
  return std::to_string(n) + " " + (n == 1 ? one : many ? many : std::string(one) + "s");
}

std::string meshLabel(const MeshId& id) {
  const auto* file = std::get_if<OpenedFileBase>(&id.base);
  std::string label = file ? file->name : formatBase(id.base);
  // By kind, in the order the panel has always named them.
  struct Kind {
    const char *one, *many;
    std::size_t count = 0;
  };
  Kind kinds[] = {{"run of random flips", "runs of random flips"},
                  {"edge flip", "edge flips"},
                  {"region retriangulated", "regions retriangulated"},
                  {"vertex move", "vertex moves"}};
  for (const Edit& edit : id.edits) {
    const std::size_t kind =
        std::visit(Overloaded{[](const RandomFlipsEdit&) { return 0; }, [](const FlipEdit&) { return 1; },
                              [](const RegionEdit&) { return 2; }, [](const MoveEdit&) { return 3; }},
                   edit);
    ++kinds[kind].count;
  }
  const char* separator = ", edited: ";
  for (const Kind& kind : kinds)
    if (kind.count > 0) label += separator + counted(kind.count, kind.one, kind.many), separator = ", ";
  return label;
}

OpenedFileBase openedFileOf(std::string_view bytes, std::string_view name) {
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(ddg::fingerprint(bytes)));
  return {hex, std::string(name)};
}

std::string shownMesh(const MeshId& id) {
  if (const auto* p = std::get_if<ProceduralBase>(&id.base)) return "shown: " + formatBase(*p) + ", made below";
  if (const auto* f = std::get_if<ShippedBase>(&id.base)) return "shown: " + f->name + ", of the teaching set";
  if (const auto* f = std::get_if<OpenedFileBase>(&id.base)) return "shown: " + f->name + ", a file opened here";
  const SceneBase& base = std::get<SceneBase>(id.base);
  const Scene* scene = findScene(base.id);
  return "shown: the scene of " + std::string(scene ? scene->title : "an exercise") +
         (scene && scene->maxLevel > 0 ? ", level " + std::to_string(base.level) : "");
}

}  // namespace lab
