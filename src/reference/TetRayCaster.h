#pragma once
// The exact ray caster behind the reference renderer: for one ray, finds every boundary
// entry (BoundaryBvh), walks the tetrahedra through face adjacency from each entry until
// the ray leaves the mesh, and integrates every cell segment exactly (TransferSegments.h)
// between the ray's tNear and tFar. Iso-surfaces (core/IsoSurface.h) are hit exactly on
// the cell segment: the segment is split at each hit, the volume in front integrated, the
// shaded surface composited, then the volume behind. Thread-safe after construction
// (trace is const).
#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "core/Camera.h"
#include "core/IsoSurface.h"
#include "core/TetMesh.h"
#include "core/TransferFunction.h"
#include "reference/BoundaryBvh.h"
#include "reference/TransferSegments.h"

namespace ptvr::reference {

struct TraceCounters {
  std::uint64_t rays = 0;
  std::uint64_t segments = 0;      // cell segments walked (including those before tNear)
  std::uint64_t pieces = 0;        // transfer-function pieces integrated
  std::uint64_t entries = 0;       // walks started at a boundary entry
  std::uint64_t reentries = 0;     // entries after the first on the same ray
  std::uint64_t fallbacks = 0;     // cells where no face passed the exact exit test
  std::uint64_t stepLimits = 0;    // walks stopped by the step limit (a loop)
  std::uint64_t skippedEntries = 0;  // entries behind the point a previous walk reached
  std::uint64_t isoHits = 0;       // iso-surface points composited

  TraceCounters& operator+=(const TraceCounters& o) {
    rays += o.rays;
    segments += o.segments;
    pieces += o.pieces;
    entries += o.entries;
    reentries += o.reentries;
    fallbacks += o.fallbacks;
    stepLimits += o.stepLimits;
    skippedEntries += o.skippedEntries;
    isoHits += o.isoHits;
    return *this;
  }
};

// What the caster draws besides the volume (Scene's isoSurfaces, light and volume).
struct IsoSettings {
  std::vector<IsoSurface> surfaces;  // any number, any order; equal values keep this order
  Light light;
  bool volume = true;  // false: the surfaces alone, no volume emission or absorption
};

class TetRayCaster {
public:
  // Keeps a reference to `mesh`; `array` indexes mesh.arrays. Call from one thread.
  // Vertex gradients (TetMesh::vertexGradients) are taken only when there are surfaces.
  TetRayCaster(const TetMesh& mesh, std::size_t array, const TransferFunction& tf,
               const IsoSettings& iso = {});

  // Premultiplied RGBA of the ray (world coordinates, unit direction) over [tNear, tFar].
  glm::dvec4 trace(const Ray& ray, TraceCounters& counters) const;
  // The same for a ray already in the mesh's local coordinates (origin − mesh.origin): a
  // caller that builds its rays from a camera shifted by −mesh.origin keeps full precision
  // for meshes far from the world origin (a world ray origin at 1e7 is rounded to 2e-9).
  glm::dvec4 traceLocal(const Ray& localRay, TraceCounters& counters) const;

  std::size_t boundaryTriangles() const { return bvh_.triangleCount(); }
  // Boundary faces left out of the BVH: those of cells that repeat a vertex, and those of
  // flat cells whose orientation could not be taken from a neighbouring boundary face.
  std::size_t skippedBoundaryFaces() const { return skippedBoundaryFaces_; }

private:
  // Walks from a boundary entry until the ray leaves the mesh; returns the t reached.
  double walk(const BoundaryHit& entry, const glm::dvec3& o, const glm::dvec3& d, double tNear,
              double tFar, RayAccumulator& acc, TraceCounters& counters) const;

  // The cell segment [t0, t1] (scalar s0 → s1, clipped to [tNear, tFar]) that crosses at
  // least one surface: volume and surfaces composited in ray order. bIn / bOut are the
  // barycentric coordinates (over the cell's slots) of the segment's ends.
  void crossSurfaces(const Tet& cell, const double bIn[4], const double bOut[4], double t0,
                     double t1, double s0, double s1, const glm::dvec3& o, const glm::dvec3& d,
                     double tNear, double tFar, RayAccumulator& acc,
                     TraceCounters& counters) const;
  // True when s0 → s1 crosses some surface value (core/IsoSurface.h's half-open rule).
  bool crossesSurface(double s0, double s1) const;

  const TetMesh& mesh_;
  std::vector<glm::dvec3> positions_;  // local (origin-relative) coordinates
  std::vector<double> scalars_;
  const std::vector<std::array<std::int32_t, 4>>* neighbors_ = nullptr;
  LinearTransferTable table_;
  BoundaryBvh bvh_;
  std::size_t skippedBoundaryFaces_ = 0;
  std::size_t maxSteps_ = 0;
  double lengthScale_ = 1;
  bool drawVolume_ = true;
  // Surfaces sorted by value (stable); isoValues_[i] = surfaces_[i].value.
  std::vector<IsoSurface> surfaces_;
  std::vector<double> isoValues_;
  std::vector<glm::dvec3> gradients_;  // per vertex, world units; empty without surfaces
  Light light_;
  glm::dvec3 lightLocal_{0.0};  // the point light in local (origin-relative) coordinates
};

}  // namespace ptvr::reference
