#pragma once
// VF-Ray's traversal on the CPU (Maximo 2010's visible-face driven ray casting): a ray
// enters the mesh at a boundary face (BoundaryEntries), then walks cell to cell through
// face adjacency, carrying the three vertices of the face it entered by, so a step
// gathers one new vertex, makes three Plücker edge tests (reference/RayEdgeTest.h's
// det(d, p − o, q − o)) and picks the exit face from their signs alone. At each boundary
// exit it asks for the next entry beyond, so non-convex meshes are re-entered in ray
// order. Each cell segment is integrated exactly (FloatTransfer) front to back, iso-
// surfaces are hit on the segment and shaded, and a ray stops once its opacity reaches
// the configured limit (early ray termination).
//
// Exactness (the reference's rules, in float): an edge's value is a function of its two
// vertices alone (the same float operations in every cell, no fused multiply-adds, and
// det(d, q, p) = −det(d, p, q) holds exactly in IEEE arithmetic), so the cells on both
// sides of a face agree on every test; an exact zero is positive in ascending vertex id,
// so a ray through an edge or vertex belongs to one face; a ray in a face plane gets
// zero weights there and a segment of no length, never a division by zero; the walk
// starts at the first entry of the whole line, so an eye inside the mesh or a near plane
// through it integrates [tNear, tFar] only. GL-free; thread-safe after construction.
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "core/Camera.h"
#include "core/IsoSurface.h"
#include "raycast/BoundaryEntries.h"
#include "raycast/FloatTransfer.h"
#include "raycast/WalkMesh.h"

namespace ptvr::raycast {

struct WalkCounters {
  std::uint64_t rays = 0;
  std::uint64_t steps = 0;       // cell segments walked (including those before tNear)
  std::uint64_t transparentSteps = 0;  // of which through culled (transparent) cells
  std::uint64_t entries = 0;     // walks started at a boundary entry
  std::uint64_t reentries = 0;   // entries after the first on one ray
  std::uint64_t terminated = 0;  // rays stopped by early ray termination
  std::uint64_t fallbacks = 0;   // cells where no face passed the exit test
  std::uint64_t stepLimits = 0;  // walks stopped by the step limit (a loop)
  std::uint64_t pieces = 0;      // transfer-function pieces integrated
  std::uint64_t isoHits = 0;

  WalkCounters& operator+=(const WalkCounters& o) {
    rays += o.rays;
    steps += o.steps;
    transparentSteps += o.transparentSteps;
    entries += o.entries;
    reentries += o.reentries;
    terminated += o.terminated;
    fallbacks += o.fallbacks;
    stepLimits += o.stepLimits;
    pieces += o.pieces;
    isoHits += o.isoHits;
    return *this;
  }
};

// What the walk draws besides the volume, and when it stops.
struct WalkSettings {
  std::vector<IsoSurface> surfaces;  // any order
  Light light;
  glm::dvec3 lightLocal{0.0};  // the point light, local (origin-relative) coordinates
  bool volume = true;
  float maxOpacity = 0.999f;  // ≥ 1: no early termination
};

// A ray in the walk's normalised space: o the point of the line nearest the mesh centre
// (so the edge tests' cross products stay small), unit d, t in normalised units.
struct WalkRay {
  glm::vec3 o, d;
  float tNear, tFar;
  // Early termination: the walk stops once the ray's own opacity reaches this (≥ 1:
  // never). WalkSettings::maxOpacity, lowered for a ray behind what is already drawn in
  // front of the mesh (Scene::front): (m − α_front) / (1 − α_front).
  float stopAlpha = 1.f;
};

// The face a ray entered its current cell by: vertices (ids), their positions relative
// to o, scalars, depths t = d·q, and the edge values e[k] of ids[k] → ids[(k + 1) % 3],
// all negative when the ray passes through the face (the orientation of the boundary
// triangle it entered by, kept from cell to cell).
struct WalkFace {
  std::uint32_t ids[3];
  glm::vec3 q[3];
  float s[3], t[3], e[3];
};

// Where a walk starts: the boundary triangle's face, the cell behind it, the slot of that
// cell's vertex opposite the face, and the entry point's t and scalar.
struct WalkStart {
  WalkFace face;
  std::uint32_t cell, fin;
  float t0, s0;
};

// det(d, p, q) = d·(p × q), p and q relative to the ray origin (RayEdgeTest.h). Fixed
// operation order and no contraction (CMakeLists: -ffp-contract=off), so swapping p and
// q negates the value exactly, and every backend (scalar, SIMD lanes) gets the same bits.
inline float edgeValue(const glm::vec3& d, const glm::vec3& p, const glm::vec3& q) {
  const float cx = p.y * q.z - p.z * q.y;
  const float cy = p.z * q.x - p.x * q.z;
  const float cz = p.x * q.y - p.y * q.x;
  return d.x * cx + d.y * cy + d.z * cz;
}

// The sign of edge a → b with the tie-break: an exact zero is positive in ascending id.
inline bool positive(float value, std::uint32_t a, std::uint32_t b) {
  return value > 0.f || (value == 0.f && a < b);
}

class RayWalk {
public:
  // Keeps references to every argument but `settings`. `visible` holds one byte per cell:
  // nonzero where the cell can contribute (EmptySpaceCulling's visibleCells); the others
  // cost a step and no integration. `gradients`: per vertex, empty without lit surfaces.
  RayWalk(const WalkMesh& mesh, const BoundaryEntries& entries, const FloatTransfer& tf,
          const std::vector<std::uint8_t>& visible, const std::vector<glm::vec3>& gradients,
          WalkSettings settings);

  // A ray in the mesh's local coordinates (as Camera::pixelRay of the camera shifted by
  // −mesh.origin) in the walk's space.
  WalkRay toWalk(const Ray& localRay) const;
  // Premultiplied RGBA.
  glm::vec4 trace(const WalkRay& ray, WalkCounters& counters) const;

  const WalkMesh& mesh() const { return mesh_; }
  const BoundaryEntries& entries() const { return entries_; }
  const std::vector<std::uint8_t>& visible() const { return visible_; }
  float lengthScale() const { return float(mesh_.radius); }
  std::size_t maxSteps() const { return maxSteps_; }
  bool hasSurfaces() const { return !isoValues_.empty(); }
  bool drawsNothing() const { return !drawVolume_ && isoValues_.empty(); }
  // Embree's t and the walk's differ by float rounding (~1e-6 of the radius): an entry
  // counts as behind the point a walk reached only beyond this.
  static constexpr float kEntryTolerance = 1e-5f;

  WalkStart begin(const Entry& entry, const WalkRay& ray) const;
  // The volume of the cell segment [t0, t1] (scalar s0 → s1) inside [tNear, tFar], for
  // scenes without surfaces.
  void integrateVolume(float t0, float t1, float s0, float s1, const WalkRay& ray,
                       FloatAccumulator& acc) const;
  // Inline: called after every integrated segment of every lane (2.6% of a frame's
  // samples out of line, perf on Oxygen Post at 512²).
  bool opaque(const FloatAccumulator& acc, const WalkRay& ray) const {
    return acc.transmittance <= 0.f || (ray.stopAlpha < 1.f && acc.alpha() >= ray.stopAlpha);
  }

private:
  using State = WalkFace;
  // Walks from the entry until the ray leaves the mesh or is opaque; returns the t reached.
  float walk(const Entry& entry, const WalkRay& ray, FloatAccumulator& acc,
             WalkCounters& counters) const;
  void integrate(const State& st, std::uint32_t cell, float t0, float t1, float s0, float s1,
                 const float wOut[3], const std::uint32_t idOut[3], const WalkRay& ray,
                 FloatAccumulator& acc, WalkCounters& counters) const;
  void crossSurfaces(const State& st, float t0, float t1, float s0, float s1, const float wOut[3],
                     const std::uint32_t idOut[3], const WalkRay& ray, FloatAccumulator& acc,
                     WalkCounters& counters) const;
  bool crossesSurface(float s0, float s1) const;

  const WalkMesh& mesh_;
  const BoundaryEntries& entries_;
  const FloatTransfer& tf_;
  const std::vector<std::uint8_t>& visible_;
  const std::vector<glm::vec3>& gradients_;
  WalkSettings settings_;
  std::vector<float> isoValues_;  // settings_.surfaces sorted by value (stable)
  std::size_t maxSteps_;
  bool drawVolume_;
};

}  // namespace ptvr::raycast
