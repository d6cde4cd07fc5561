#pragma once
// HAPT's shader variants: what the scene and the configuration compile into the program
// (the node and iso-surface counts, the projection, the interpolation and integration
// modes, the profiling switches), its name, and the files and #defines it is built from.
// The name is the key of the renderer's ProgramCache (stages/ProgramCache.h) and the
// frame's note "shader variant: hapt [...]".
#include <string>

#include "gl/Program.h"
#include "hapt/HaptRenderer.h"

namespace ptvr {

// What the scene asks of the shader beyond the renderer's configuration.
struct SceneVariant {
  int nodeCount = 0;
  int isoCount = 0;       // HAPT_ISO_COUNT; 0: no iso code at all
  bool volume = true;     // false: HAPT_NO_VOLUME
  bool parallel = false;  // HAPT_ORTHOGRAPHIC: parallel projection
  bool unlit = false;     // HAPT_ISO_UNLIT: surfaces without normals (Light::needsNormals)
};

// "4 exact ppi iso 2 perspective": the variant's name.
std::string variantKey(const SceneVariant& variant, const HaptConfig& config);

// hapt.vert, hapt_exact.geom (HaptInterpolation::Exact) or hapt_fan.geom, hapt.frag
// ("--projection gs"; otherwise hapt_cells.vert and hapt.frag), and the variant's #defines; labelled "hapt [<variantKey>]".
ProgramDesc haptProgramDesc(const SceneVariant& variant, const HaptConfig& config);

// "--projection compute": hapt_project.comp with the same #defines, labelled
// "hapt projection [<variantKey>]".
ProgramDesc haptProjectProgramDesc(const SceneVariant& variant, const HaptConfig& config);

}  // namespace ptvr
