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
         (config.constantFragment ? " constant-fragment" : "") +
         (config.textureBuffers ? " texture-buffers" : "");
}

ProgramDesc haptProgramDesc(const SceneVariant& variant, const HaptConfig& config) {
  const bool exact = config.interpolation == HaptInterpolation::Exact;
  ProgramDesc desc;
  desc.vertex = "hapt.vert";
  // One geometry stage per interpolation mode, sharing hapt_geom_common.glsl.
  desc.geometry = exact ? "hapt_exact.geom" : "hapt_fan.geom";
  desc.fragment = "hapt.frag";
  desc.defines = {"HAPT_NODE_COUNT " + std::to_string(variant.nodeCount)};
  if (variant.isoCount > 0) desc.defines.push_back("HAPT_ISO_COUNT " + std::to_string(variant.isoCount));
  if (!variant.volume) desc.defines.push_back("HAPT_NO_VOLUME");
  if (variant.parallel) desc.defines.push_back("HAPT_ORTHOGRAPHIC");
  if (variant.unlit) desc.defines.push_back("HAPT_ISO_UNLIT");
  // hapt.frag and hapt_geom_common.glsl read HAPT_EXACT too.
  if (exact) desc.defines.push_back("HAPT_EXACT");
  if (config.integration == HaptIntegration::Linear) desc.defines.push_back("HAPT_INTEGRATE_LINEAR");
  if (config.integration == HaptIntegration::PsiTable) desc.defines.push_back("HAPT_PSI_TABLE");
  if (config.integration == HaptIntegration::Preint) {
    desc.defines.push_back("HAPT_PREINT_TABLE");
    desc.defines.push_back("HAPT_PREINT_AXIS 2");  // LengthAxis::Log, the table's default
  }
  if (config.constantFragment) desc.defines.push_back("HAPT_CONSTANT_FRAGMENT");
  if (config.textureBuffers) desc.defines.push_back("HAPT_TEXTURE_BUFFERS");
  desc.label = "hapt [" + variantKey(variant, config) + "]";
  return desc;
}

}  // namespace ptvr
