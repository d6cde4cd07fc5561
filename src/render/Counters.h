#pragma once
// The names of FrameStats counters, declared once: renderers set them, `--stats`, the
// bench's table and the tests read them by these constants, so a renamed or misspelt
// counter is a compile error rather than a column that silently reads -1.
namespace ptvr::counter {

// HAPT (and any renderer built from the stages)
inline constexpr const char* kTets = "tets";
inline constexpr const char* kGpuBytes = "gpu bytes";
inline constexpr const char* kSorterPrepares = "sorter prepares";
inline constexpr const char* kOrderBytesUploaded = "order bytes uploaded";
inline constexpr const char* kScalarBytesUploaded = "scalar bytes uploaded";
inline constexpr const char* kCellsCulled = "cells culled";
inline constexpr const char* kCellsOutsideView = "cells outside the view";
inline constexpr const char* kCellsDrawn = "cells drawn";
inline constexpr const char* kCellsSorted = "cells sorted";
inline constexpr const char* kSortSkipped = "sort skipped";
inline constexpr const char* kIsoSurfaces = "iso surfaces";
inline constexpr const char* kGradientBytesUploaded = "gradient bytes uploaded";
// 1 when the frame drew with transfer-function data (visible list, pre-integration table)
// one edit behind while it is rebuilt in the background (Scene::interactive frames only)
inline constexpr const char* kTfTablesPending = "tf tables pending";

// The reference ray caster
inline constexpr const char* kRays = "rays";
inline constexpr const char* kCellSegments = "cell segments";
inline constexpr const char* kPieces = "pieces";
inline constexpr const char* kBoundaryEntries = "boundary entries";
inline constexpr const char* kBoundaryReentries = "boundary re-entries";
inline constexpr const char* kWalkFallbacks = "walk fallbacks";
inline constexpr const char* kWalkStepLimits = "walk step limits";
inline constexpr const char* kSkippedEntries = "skipped entries";
inline constexpr const char* kSkippedBoundaryFaces = "skipped boundary faces";
inline constexpr const char* kIsoHits = "iso hits";
inline constexpr const char* kThreads = "threads";

// The raycast renderer (besides the reference's walk counters above)
inline constexpr const char* kStepsPerRay = "steps per ray";
inline constexpr const char* kTerminatedRays = "terminated rays";
// Steps through cells the transfer function makes transparent (a step, no integration):
// what skipping runs of empty space could save at most.
inline constexpr const char* kTransparentSteps = "transparent steps";

// Bricks (render/BrickedRenderer.h): the frame's bricks, those drawn, those left out
// because every pixel they cover was already opaque, those streamed this frame and their
// bytes, the resident bricks' bytes, the cells clipping added and what the bricks hold
// on the host (for bricks on disk: the resident ones read so far and the streamed ones in
// flight at once), and what this frame read from a brick cache. The renderers' own counters are summed over the bricks (see there).
inline constexpr const char* kBricks = "bricks";
inline constexpr const char* kBricksDrawn = "bricks drawn";
inline constexpr const char* kBricksHidden = "bricks hidden";
inline constexpr const char* kBricksStreamed = "bricks streamed";
inline constexpr const char* kBytesStreamed = "bytes streamed";
inline constexpr const char* kBytesResident = "bytes resident";
inline constexpr const char* kCellsAddedByClipping = "cells added by clipping";
inline constexpr const char* kBrickHostBytes = "brick host bytes";
inline constexpr const char* kBytesRead = "bytes read from cache";

}  // namespace ptvr::counter
