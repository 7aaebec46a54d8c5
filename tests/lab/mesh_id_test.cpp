// Mesh ids: what links write for the mesh shown, read back to the same id.

#include "mesh_id.h"

#include "exercises.h"

#include <gtest/gtest.h>

#include "random.h"

namespace lab {
namespace {

TEST(MeshId, AProceduralIdReadsWithItsDefaultsMadeExplicit) {
  const auto parsed = parseMeshId("torus:-5");
  ASSERT_TRUE(parsed);
  const auto& base = std::get<ProceduralBase>(parsed->id.base);
  EXPECT_EQ(base.resolution, ddg::defaultResolution("torus"));
  EXPECT_EQ(base.tessellation, ddg::tessellationsOf("torus").front());
  EXPECT_EQ(base.seed, 1u);
  EXPECT_EQ(formatMeshId(parsed->id), "torus:" + std::to_string(base.resolution) + ":regular:1");
  EXPECT_EQ(formatMeshId(parseMeshId("cube:2:random-flips:7:quads")->id), "cube:2:random-flips:7:quads");
  EXPECT_EQ(formatMeshId(parseMeshId("cube:2:nonsense:abc")->id),
            "cube:2:" + std::string(ddg::tessellationId(ddg::tessellationsOf("cube").front())) + ":0");
}

TEST(MeshId, EveryKindOfBaseAndEditRoundTrips) {
  for (const char* text :
       {"icosphere:3:regular:1+flips:5:4+flip:3-9+region:12:2:delaunay:4+move:7:0.25:-1.4999999999999999e-07:3",
        "scene:polygon", "scene:one-ring+move:1:0:0:0.5", "scene:laplacian:4", "scene:tetrahedra", "file:bunny.obj+flips:1:1",
        "obj:0123456789abcdef:my%20mesh%2Bv2.obj+flip:1-2", "obj:old-style.obj"}) {
    const auto parsed = parseMeshId(text);
    ASSERT_TRUE(parsed) << text;
    EXPECT_FALSE(parsed->badEdit) << text;
    EXPECT_EQ(formatMeshId(parsed->id), text);
    EXPECT_EQ(parseMeshId(formatMeshId(parsed->id))->id, parsed->id) << text;
  }
  EXPECT_EQ(formatMeshId(parseMeshId("scene:laplacian")->id),
            "scene:laplacian:" + std::to_string(findScene("laplacian")->defaultLevel));
  const auto file = parseMeshId("obj:0123456789abcdef:my%20mesh%2Bv2.obj");
  EXPECT_EQ(std::get<OpenedFileBase>(file->id.base).name, "my mesh+v2.obj");
  EXPECT_EQ(std::get<OpenedFileBase>(parseMeshId("obj:old-style.obj")->id.base).fingerprint, "");
}

TEST(MeshId, AMoveKeepsItsCoordinatesToTheBit) {
  ddg::Random rng(7);
  for (int i = 0; i < 1000; ++i) {
    const Vec3 p(rng.uniform(-1e6, 1e6), rng.uniform(-1e-9, 1e-9),
                 std::ldexp(rng.uniform(-1, 1), int(rng.uniform(-300, 300))));
    const std::string text = formatEdit(MoveEdit{41, p});
    EXPECT_EQ(text.find('+'), std::string::npos) << text;  // a '+' would end the edit
    const auto edit = parseEdit(text);
    ASSERT_TRUE(edit) << text;
    EXPECT_EQ(std::get<MoveEdit>(*edit), (MoveEdit{41, p})) << text;
  }
}

TEST(MeshId, TheFirstPartThatIsNoEditIsKeptAndTheEditsBeforeIt) {
  const auto parsed = parseMeshId("cube:2:regular:1+flips:1:2++flip:1-2");
  ASSERT_TRUE(parsed);
  EXPECT_EQ(parsed->id.edits.size(), 1u);
  EXPECT_EQ(parsed->badEdit, "");
  for (const char* bad : {"flip:0-3", "flip:3", "move:0:1:2:3", "move:1:2:3", "region:1:2:spiral:3",
                          "region:0:1:random:1", "flips:1", "swap:1:2"})
    EXPECT_FALSE(parseEdit(bad)) << bad;
  EXPECT_EQ(std::get<RegionEdit>(*parseEdit("region:3:999:random:1")).rings, kMaxRegionRings);
}

TEST(MeshId, ABaseOfNoShapeSceneOrFileSaysWhatThereIs) {
  for (const char* text : {"", "+++", "blob:3", "scene:nope", "scene:polygon:extra", "scene:polygon:1",
                           "scene:laplacian:6", "scene:laplacian:-1", "scene:laplacian:x", "scene:laplacian:2:3", "obj:"}) {
    std::string why;
    EXPECT_FALSE(parseMeshId(text, &why)) << text;
    EXPECT_FALSE(why.empty()) << text;
  }
  std::string why;
  parseMeshId("blob:3", &why);
  EXPECT_NE(why.find("icosphere"), std::string::npos) << why;
  EXPECT_NE(why.find("scene:polygon"), std::string::npos) << why;
  parseMeshId("obj:", &why);
  EXPECT_EQ(why, "names no file");
  parseMeshId("scene:laplacian:9", &why);
  EXPECT_EQ(why, "scene:laplacian takes a level from 0 to 5");
}

TEST(MeshId, TheLabelNamesTheBaseAndCountsTheEditsByKind) {
  EXPECT_EQ(meshLabel(parseMeshId("cube:2:regular:1")->id), "cube:2:regular:1");
  EXPECT_EQ(meshLabel(parseMeshId("cube:2:regular:1+move:1:0:0:0+flips:1:2+move:2:0:0:0+flip:1-2")->id),
            "cube:2:regular:1, edited: 1 run of random flips, 1 edge flip, 2 vertex moves");
  EXPECT_EQ(meshLabel(parseMeshId("obj:0123456789abcdef:a%26b.obj+region:1:1:random:1")->id),
            "a&b.obj, edited: 1 region retriangulated");
}

TEST(MeshId, AnOpenedFileIsNamedByItsBytesAndName) {
  const OpenedFileBase a = openedFileOf("v 0 0 0\n", "a.obj"), b = openedFileOf("v 0 0 1\n", "a.obj");
  EXPECT_EQ(a.fingerprint.size(), 16u);
  EXPECT_NE(a.fingerprint, b.fingerprint);
  EXPECT_EQ(openedFileOf("v 0 0 0\n", "a.obj"), a);
}

TEST(MeshId, TheMeshSectionSaysWhatIsShownNotTheLastShape) {
  auto shown = [](const char* id) { return shownMesh(parseMeshId(id)->id); };
  EXPECT_EQ(shown("torus:8:regular:1+flips:1:3"), "shown: torus:8:regular:1, made below");
  EXPECT_EQ(shown("file:bunny.obj"), "shown: bunny.obj, of the teaching set");
  EXPECT_EQ(shown("obj:0123456789abcdef:scan.obj"), "shown: scan.obj, a file opened here");
  EXPECT_EQ(shown("scene:polygon"), std::string("shown: the scene of ") + findScene("polygon")->title);
  EXPECT_EQ(shown("scene:laplacian:3"), std::string("shown: the scene of ") + findScene("laplacian")->title + ", level 3");
}

}  // namespace
}  // namespace lab
