#include "hapt/HaptVariant.h"

#include "hapt/HaptParams.h"

namespace ptvr {

std::string variantKey(const SceneVariant& v, const HaptConfig& config) {
  // The modes by their declared names (hapt/HaptParams.h), so a new value names itself.
  return std::to_string(v.nodeCount) + " " + std::string(valueName(config.interpolation)) + " " +
         std::string(valueName(config.integration)) +
         (v.isoCount > 0 ? " iso " + std::to_string(v.isoCount) + (v.unlit ? " unlit" : "")
                         : std::string()) +
         (v.volume ? "" : " no-volume") + (v.parallel ? " parallel" : " perspective") +
         (config.projection != HaptProjection::Gs
              ? " projection " + std::string(valueName(config.projection)) +
                    (config.recordFetch ? " record-fetch" : "") + (config.indexedCorners ? "" : " unindexed")
              : std::string()) +
         (config.constantFragment ? " constant-fragment" : "") +
         (config.textureBuffers ? " texture-buffers" : "");
}

namespace {

// The #defines of a variant: what its name (variantKey) says, in the shaders' words.
std::vector<std::string> variantDefines(const SceneVariant& variant, const HaptConfig& config) {
  const bool exact = config.interpolation == HaptInterpolation::Exact;
  std::vector<std::string> defines = {"HAPT_NODE_COUNT " + std::to_string(variant.nodeCount)};
  if (variant.isoCount > 0) defines.push_back("HAPT_ISO_COUNT " + std::to_string(variant.isoCount));
  if (!variant.volume) defines.push_back("HAPT_NO_VOLUME");
  if (variant.parallel) defines.push_back("HAPT_ORTHOGRAPHIC");
  if (variant.unlit) defines.push_back("HAPT_ISO_UNLIT");
  // hapt.frag and hapt_geom_common.glsl read HAPT_EXACT too.
  if (exact) defines.push_back("HAPT_EXACT");
  if (config.integration == HaptIntegration::Linear) defines.push_back("HAPT_INTEGRATE_LINEAR");
  if (config.integration == HaptIntegration::PsiTable) defines.push_back("HAPT_PSI_TABLE");
  if (config.integration == HaptIntegration::Preint || config.integration == HaptIntegration::PreintWhole) {
    defines.push_back("HAPT_PREINT_TABLE");
    defines.push_back("HAPT_PREINT_AXIS 2");  // LengthAxis::Log, the table's default
    if (config.integration == HaptIntegration::PreintWhole) defines.push_back("HAPT_PREINT_WHOLE");
  }
  if (config.constantFragment) defines.push_back("HAPT_CONSTANT_FRAGMENT");
  if (config.textureBuffers) defines.push_back("HAPT_TEXTURE_BUFFERS");
  if (config.projection != HaptProjection::Gs) {
    if (config.recordFetch) defines.push_back("HAPT_RECORD_FETCH");
    if (config.indexedCorners) defines.push_back("HAPT_INDEXED_CORNERS");
  }
  return defines;
}

}  // namespace

ProgramDesc haptProgramDesc(const SceneVariant& variant, const HaptConfig& config) {
  const bool exact = config.interpolation == HaptInterpolation::Exact;
  ProgramDesc desc;
  if (config.projection == HaptProjection::Gs) {
    desc.vertex = "hapt.vert";
    // One geometry stage per interpolation mode, sharing hapt_geom_common.glsl.
    desc.geometry = exact ? "hapt_exact.geom" : "hapt_fan.geom";
  } else {
    desc.vertex = "hapt_cells.vert";  // the records of hapt_project.comp or the CPU
  }
  desc.fragment = "hapt.frag";
  desc.defines = variantDefines(variant, config);
  desc.label = "hapt [" + variantKey(variant, config) + "]";
  return desc;
}

ProgramDesc haptProjectProgramDesc(const SceneVariant& variant, const HaptConfig& config) {
  ProgramDesc desc;
  desc.compute = "hapt_project.comp";
  desc.defines = variantDefines(variant, config);
  desc.label = "hapt projection [" + variantKey(variant, config) + "]";
  return desc;
}

}  // namespace ptvr
