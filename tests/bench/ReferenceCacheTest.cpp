#include <gtest/gtest.h>

#include "bench/ReferenceCache.h"
#include "scene/IsoOptionText.h"

using namespace ptvr;
using namespace ptvr::bench;

namespace {

ReferenceInputs inputs() {
  ReferenceInputs in;
  in.mesh = {"/m/post.vtk", 246846, 1700000000000000000};
  in.array = "Pressure";
  return in;
}

Scene scene() {
  Scene s;
  s.width = 64;
  s.height = 48;
  s.tf = TransferFunction({{0.0, {0, 0, 1}, 0.0}, {1.0, {1, 0, 0}, 0.5}}, 0.2);
  s.camera.position = {0, 0, 5};
  return s;
}

}  // namespace

TEST(BenchReferenceCacheTest, HashIsStableAndHex) {
  const std::string h = referenceHash(inputs(), scene());
  EXPECT_EQ(h.size(), 16u);
  EXPECT_EQ(h, referenceHash(inputs(), scene()));
  EXPECT_EQ(h.find_first_not_of("0123456789abcdef"), std::string::npos);
}

TEST(BenchReferenceCacheTest, HashChangesWithEverythingThatShapesTheImage) {
  const std::string base = referenceHash(inputs(), scene());
  auto differs = [&](auto&& change) {
    ReferenceInputs in = inputs();
    Scene s = scene();
    change(in, s);
    return referenceHash(in, s) != base;
  };
  EXPECT_TRUE(differs([](ReferenceInputs&, Scene& s) { s.camera.position.x += 1e-9; }));
  EXPECT_TRUE(differs([](ReferenceInputs&, Scene& s) { s.camera.azimuth(10); }));
  EXPECT_TRUE(differs([](ReferenceInputs&, Scene& s) { s.camera.parallel = true; }));
  EXPECT_TRUE(differs([](ReferenceInputs&, Scene& s) { s.camera.viewAngle = 31; }));
  EXPECT_TRUE(differs([](ReferenceInputs&, Scene& s) { s.width = 65; }));
  EXPECT_TRUE(differs([](ReferenceInputs&, Scene& s) { s.height = 49; }));
  EXPECT_TRUE(differs([](ReferenceInputs&, Scene& s) { s.tf.setUnitDistance(0.3); }));
  EXPECT_TRUE(differs([](ReferenceInputs&, Scene& s) { s.tf.rescale(0, 2); }));
  EXPECT_TRUE(differs([](ReferenceInputs&, Scene& s) {
    s.tf = TransferFunction({{0.0, {0, 0, 1}, 0.0}, {1.0, {1, 0, 0}, 0.6}}, 0.2);
  }));
  EXPECT_TRUE(differs([](ReferenceInputs& in, Scene&) { in.mesh.mtimeNs += 1; }));
  EXPECT_TRUE(differs([](ReferenceInputs& in, Scene&) { in.mesh.size += 1; }));
  EXPECT_TRUE(differs([](ReferenceInputs& in, Scene&) { in.mesh.path = "/m/other.vtk"; }));
  EXPECT_TRUE(differs([](ReferenceInputs& in, Scene&) { in.q = {"/m/q.bin", 1, 2}; }));
  EXPECT_TRUE(differs([](ReferenceInputs& in, Scene&) { in.array = "Density"; }));
  EXPECT_TRUE(differs([](ReferenceInputs& in, Scene&) { in.timeStep = 1; }));
  // The renderer-only parts of a scene (what the reference ignores) do not.
  EXPECT_FALSE(differs([](ReferenceInputs&, Scene& s) { s.tf.name = "renamed"; }));
}

// Iso-surfaces (issue #6): a scene with them never reuses a reference made without them,
// and the key of a scene without them is what it was before they existed (caches stay
// valid): the same lines, ending with the size.
TEST(BenchReferenceCacheTest, KeyWithoutIsoSurfacesIsUnchanged) {
  const std::string key = referenceKeyText(inputs(), scene());
  EXPECT_EQ(key.find("iso"), std::string::npos);
  EXPECT_EQ(key.find("light"), std::string::npos);
  EXPECT_EQ(key.find("volume"), std::string::npos);
  const std::string tail = "size: 64x48\n";
  EXPECT_EQ(key.compare(key.size() - tail.size(), tail.size(), tail), 0);
  // The light alone shapes nothing without surfaces.
  Scene s = scene();
  s.light.headlight = false;
  s.light.position = {1, 2, 3};
  EXPECT_EQ(referenceHash(inputs(), s), referenceHash(inputs(), scene()));
}

TEST(BenchReferenceCacheTest, HashChangesWithIsoSurfacesLightAndVolume) {
  Scene withIso = scene();
  withIso.isoSurfaces = parseIsoSurfaces("--iso", "0.5:red:0.8");
  const std::string plain = referenceHash(inputs(), scene());
  const std::string iso = referenceHash(inputs(), withIso);
  EXPECT_NE(iso, plain);
  EXPECT_NE(referenceKeyText(inputs(), withIso).find("iso: 0.5:#ff0000:0.8\n"), std::string::npos);
  auto differs = [&](auto&& change) {
    Scene s = withIso;
    change(s);
    return referenceHash(inputs(), s) != iso;
  };
  EXPECT_TRUE(differs([](Scene& s) { s.isoSurfaces[0].value = 0.5 + 1e-12; }));
  EXPECT_TRUE(differs([](Scene& s) { s.isoSurfaces[0].color.g = 1e-6; }));  // below a byte
  EXPECT_TRUE(differs([](Scene& s) { s.isoSurfaces[0].opacity = 0.7; }));
  EXPECT_TRUE(differs([](Scene& s) { s.isoSurfaces.push_back(s.isoSurfaces[0]); }));
  EXPECT_TRUE(differs([](Scene& s) { s.light.headlight = false; }));
  EXPECT_TRUE(differs([](Scene& s) {
    s.light.headlight = false;
    s.light.position = {0, 0, 1};
  }));
  EXPECT_TRUE(differs([](Scene& s) { s.light.shininess = 41; }));
  EXPECT_TRUE(differs([](Scene& s) { s.light.ambient = 0.2; }));
  EXPECT_TRUE(differs([](Scene& s) { s.volume = false; }));
  EXPECT_FALSE(differs([](Scene&) {}));
}
