#pragma once
// The meshes and views of the stability cases (issue 7), shared by the renderers' tests
// (tests/stability for hapt and the reference, tests/raycast for raycast) so that each
// renderer is checked on the same cells: a mesh builder that merges equal positions, the
// unit tetrahedron T0 and its splits, and the degenerate cells with the views that put
// them on a knife edge.
#include <array>
#include <map>
#include <string>
#include <tuple>
#include <vector>

#include <glm/vec3.hpp>

#include "core/TetMesh.h"
#include "core/TransferFunction.h"
#include "render/Scene.h"
#include "sort/testing/SyntheticMeshes.h"

namespace ptvr::stability {

using V = glm::dvec3;

// A mesh from world positions (duplicates merged, so shared faces share vertices).
struct MeshBuilder {
  std::map<std::tuple<double, double, double>, std::uint32_t> index;
  std::vector<V> world;
  std::vector<Tet> tets;
  std::uint32_t vertex(const V& p) {
    auto [it, added] = index.try_emplace({p.x, p.y, p.z}, std::uint32_t(world.size()));
    if (added) world.push_back(p);
    return it->second;
  }
  void tet(const V& a, const V& b, const V& c, const V& d) {
    tets.push_back({vertex(a), vertex(b), vertex(c), vertex(d)});
  }
  TetMesh build() const {
    TetMesh m;
    m.setWorldPositions(world);
    m.tets = tets;
    PointArray s{"s", {}};
    for (const auto& w : world) s.values.push_back(float(w.x + w.y + w.z));
    m.arrays = {s};
    return m;
  }
};

inline const V kT0[4] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};

// 1 → 8 by edge midpoints (4 corner tets and the octahedron around the m02–m13 diagonal).
inline void split8(MeshBuilder& mb, const V v[4], int levels) {
  if (levels == 0) {
    mb.tet(v[0], v[1], v[2], v[3]);
    return;
  }
  auto m = [&](int i, int j) { return 0.5 * (v[i] + v[j]); };
  const V t[8][4] = {{v[0], m(0, 1), m(0, 2), m(0, 3)}, {v[1], m(0, 1), m(1, 2), m(1, 3)},
                     {v[2], m(0, 2), m(1, 2), m(2, 3)}, {v[3], m(0, 3), m(1, 3), m(2, 3)},
                     {m(0, 2), m(1, 3), m(0, 1), m(0, 3)}, {m(0, 2), m(1, 3), m(0, 3), m(2, 3)},
                     {m(0, 2), m(1, 3), m(2, 3), m(1, 2)}, {m(0, 2), m(1, 3), m(1, 2), m(0, 1)}};
  for (const auto& c : t) split8(mb, c, levels - 1);
}
// 1 → 4 around the centroid: thin cells with many internal faces meeting at one point.
inline void split4(MeshBuilder& mb, const V v[4], int levels) {
  if (levels == 0) {
    mb.tet(v[0], v[1], v[2], v[3]);
    return;
  }
  const V c = 0.25 * (v[0] + v[1] + v[2] + v[3]);
  for (int f = 0; f < 4; ++f) {
    V t[4] = {v[0], v[1], v[2], v[3]};
    t[f] = c;
    split4(mb, t, levels - 1);
  }
}

struct View {
  double azimuth = 30, elevation = 20;
  bool parallel = true;
};

// A square image of `mesh` from `view`, the clipping range fitted to the mesh.
inline Scene makeScene(const TetMesh& mesh, const View& view, const TransferFunction& tf, int size = 48) {
  Scene s;
  s.mesh = &mesh;
  s.camera = Camera::reset(mesh.bounds());
  s.camera.azimuth(view.azimuth);
  s.camera.elevation(view.elevation);
  s.camera.orthogonalizeViewUp();
  s.camera.parallel = view.parallel;
  s.camera.resetClippingRange(mesh.bounds());
  s.tf = tf;
  s.width = s.height = size;
  return s;
}

inline TransferFunction constantTf(double opacity, double unit = 1.0) {
  return TransferFunction({{-1e9, {1.0, 0.5, 0.25}, opacity}, {1e9, {1.0, 0.5, 0.25}, opacity}}, unit);
}

// --- degenerate cells --------------------------------------------------------------------
struct DegenerateCase {
  std::string name;
  TetMesh mesh;
  View view;
};

inline std::vector<DegenerateCase> degenerateCases() {
  std::vector<DegenerateCase> cases;
  auto withT0 = [](std::vector<std::array<V, 4>> extra) {
    MeshBuilder mb;
    mb.tet(kT0[0], kT0[1], kT0[2], kT0[3]);
    for (const auto& t : extra) mb.tet(t[0], t[1], t[2], t[3]);
    return mb.build();
  };
  // mean volume ≈ 1/12; a sliver of volume 1e-6 of it: ε/6 = 1e-6/12
  const double eps = 5e-7;
  cases.push_back({"sliver", withT0({{V(1.2, 0, 0), V(2.2, 0, 0), V(1.2, 1, 0), V(2.2, 1, eps)}}), {}});
  cases.push_back({"sliverFaceOn", withT0({{V(1.2, 0, 0), V(2.2, 0, 0), V(1.2, 1, 0), V(2.2, 1, eps)}}), {0, 0, true}});
  cases.push_back({"sliverEdgeOn", withT0({{V(1.2, 0, 0), V(2.2, 0, 0), V(1.2, 1, 0), V(2.2, 1, eps)}}), {0, 90, true}});
  cases.push_back({"coplanar", withT0({{V(1.2, 0, 0), V(2.2, 0, 0), V(1.2, 1, 0), V(2.2, 1, 0)}}), {}});
  cases.push_back({"zeroVolumeRepeated", withT0({{V(1.2, 0, 0), V(2.2, 0, 0), V(2.2, 0, 0), V(1.2, 1, 0)}}), {}});
  cases.push_back({"collinear", withT0({{V(1.2, 0, 0), V(1.7, 0, 0), V(2.2, 0, 0), V(2.7, 0, 0)}}), {}});
  {
    MeshBuilder mb;
    mb.tet(kT0[1], kT0[0], kT0[2], kT0[3]);  // negative signed volume
    cases.push_back({"inverted", mb.build(), {}});
  }
  cases.push_back({"faceOnProjectingVertices", withT0({}), {0, 0, true}});   // (0,0,1) onto (0,0,0)
  cases.push_back({"faceOnPerspective", withT0({}), {0, 0, false}});
  cases.push_back({"edgeOnOrtho", withT0({}), {90, 0, true}});    // face y = 0 edge-on, from +x
  cases.push_back({"edgeOnPerspective", withT0({}), {90, 0, false}});
  cases.push_back({"edgeAlongView", withT0({}), {0, 90, true}});  // from +y: edge (0,0,0)-(0,1,0) a point
  return cases;
}

// --- cells crossing the near plane; the camera on a face plane -------------------------
// The Kuhn grid 3x3x3 of side 1 these cameras look at (all values 0: the image is the
// cells' thickness alone).
inline TetMesh faceGrid() {
  TetMesh mesh = ptvr::testing::kuhnGrid(3, 3, 3, 1.0 / 3);
  for (auto& v : mesh.arrays[0].values) v = 0;
  return mesh;
}

struct CameraCase {
  std::string name;
  Camera camera;
};

// From `base` (makeScene's camera on faceGrid()): the near plane through the mesh centre,
// the eye inside the mesh, the eye in the plane of many internal faces, and in a boundary
// face's plane.
inline std::vector<CameraCase> awkwardCameras(const Camera& base) {
  std::vector<CameraCase> cases;
  Camera c = base;
  c.nearClip = c.distance();  // the near plane through the mesh centre
  cases.push_back({"nearPlaneThroughCentre", c});
  Camera inside = base;
  inside.position = V(0.5, 0.45, 0.4);  // the eye inside the mesh
  inside.focalPoint = V(0.5, 0.5, 0.0);
  inside.viewUp = V(0, 1, 0);
  inside.viewAngle = 90;
  inside.nearClip = 1e-3;
  inside.farClip = 10;
  inside.elevatedUp.reset();
  cases.push_back({"eyeInsideMesh", inside});
  Camera onFace = inside;
  onFace.position = V(3.0, 2.0, 1.0 / 3);  // in the plane z = 1/3 of many internal faces
  onFace.focalPoint = V(0.5, 0.5, 1.0 / 3);
  onFace.viewAngle = 30;
  onFace.nearClip = 0.1;
  cases.push_back({"cameraOnInternalFacePlane", onFace});
  Camera onBoundary = onFace;
  onBoundary.position.z = onBoundary.focalPoint.z = 0.0;  // on the boundary plane z = 0
  cases.push_back({"cameraOnBoundaryFacePlane", onBoundary});
  return cases;
}

}  // namespace ptvr::stability
