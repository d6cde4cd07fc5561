#pragma once
// Empty-space culling, GL-free (stages/VisibleSet.h applies it per frame): a cell whose
// scalar range [lo, hi] has zero opacity everywhere under the transfer function
// contributes nothing to the image (its emission is weighted by τ and its transmittance
// is 1), so it can be left out before sorting and drawing. The per-cell ranges depend on
// the mesh and the array only; the visible list on the ranges and the transfer function's
// opacity curve only (not on colour, unit distance or the view), so a view change costs
// nothing here.
//
// The culled cells never reach the GPU: culling spares them the sort, the order upload,
// the geometry stage, rasterisation and their fragments. With culling off (`--cull off`)
// every cell is drawn, the transparent ones included (they add exactly nothing).
//
// Iso-surfaces: a cell whose range holds an iso-value may show a surface, so it is never
// culled; the test is the closed interval lo ≤ v ≤ hi (conservative: the half-open
// crossing rule of core/IsoSurface.h never hits a cell outside it). Values are compared
// as the GPU sees them, in float. Without the volume (Scene::volume false) only such
// cells are kept.
#include <cstdint>
#include <span>
#include <vector>

#include "core/TetMesh.h"
#include "core/TransferFunction.h"

namespace ptvr {

// True when opacity(s) > 0 for some s in [lo, hi], exactly for the piecewise-linear
// function (evaluate's semantics: linear between nodes, clamped outside, at a step the
// later node holds for s ≥ x). A linear piece is positive somewhere on an open stretch
// iff one of its end limits is, so it suffices to check the values at lo and hi, the
// left limit at hi, and the left and right values at each node strictly inside (middle
// nodes of a triple step hold nowhere). lo > hi or a NaN end: true (never cull what the
// shader would decide on). A function without nodes is transparent: false.
bool intervalHasOpacity(const TransferFunction& tf, float lo, float hi);

// Per cell (ScalarRange from core/TetMesh.h), the min and max of the array at its four vertices. O(cells); throws Error
// naming the cell when a vertex index is outside `values`.
std::vector<ScalarRange> cellScalarRanges(const TetMesh& mesh, std::span<const float> values);

// Ids, in increasing order, of the cells whose range has nonzero opacity. O(cells · log
// nodes).
std::vector<std::uint32_t> visibleCells(const TransferFunction& tf,
                                        std::span<const ScalarRange> ranges);

// True when the two functions have the same opacity curve (same node x and opacity, in
// order): the visible list depends on nothing else.
bool sameOpacityCurve(const TransferFunction& a, const TransferFunction& b);

// True when some value of `sortedIsoValues` (ascending) lies in [lo, hi]. O(log n).
bool intervalHoldsIso(std::span<const float> sortedIsoValues, float lo, float hi);

// The cells that can contribute to the image: those with nonzero opacity (when `volume`)
// and those whose range holds an iso-value. Ids in increasing order.
std::vector<std::uint32_t> visibleCells(const TransferFunction& tf,
                                        std::span<const ScalarRange> ranges,
                                        std::span<const float> sortedIsoValues, bool volume);

}  // namespace ptvr
