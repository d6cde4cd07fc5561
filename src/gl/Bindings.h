#pragma once
// Binding points shared by C++ and GLSL, mirroring shaders/bindings.glsl
// (PTVR_BINDING_<NAME> there, binding::<name> here). GL-free. tests/gl/BindingsTest.cpp
// checks both directions, so add a binding to both files.
namespace ptvr::binding {

// X(NAME as in GLSL without PTVR_BINDING_, C++ constant, number)
#define PTVR_BINDINGS(X)                  \
  X(SSBO_POSITIONS, ssboPositions, 0)     \
  X(SSBO_SCALARS, ssboScalars, 1)         \
  X(SSBO_TETS, ssboTets, 2)               \
  X(SSBO_ORDER, ssboOrder, 3)             \
  X(SSBO_KEYS, ssboKeys, 4)               \
  X(SSBO_SCRATCH, ssboScratch, 5)         \
  X(SSBO_COUNTERS, ssboCounters, 6)       \
  X(SSBO_GRADIENTS, ssboGradients, 7)     \
  X(SSBO_CELL_RECORDS, ssboCellRecords, 8) \
  X(SSBO_RAYS, ssboRays, 9)               \
  X(SSBO_ENTRIES, ssboEntries, 10)        \
  X(SSBO_ENTRY_LIST, ssboEntryList, 11)   \
  X(SSBO_IMAGE, ssboImage, 12)            \
  X(SSBO_VISIBLE, ssboVisible, 13)        \
  X(SSBO_BOUNDARY, ssboBoundary, 14)      \
  X(UBO_FRAME, uboFrame, 0)               \
  X(UBO_PARAMS, uboParams, 1)             \
  X(UBO_ISO, uboIso, 2)                   \
  X(TEX_TRANSFER, texTransfer, 0)         \
  X(TEX_PSI, texPsi, 1)                   \
  X(TEX_IMAGE, texImage, 2)               \
  X(TEX_PREINT, texPreint, 3)             \
  X(TEX_POSITIONS, texPositions, 4)       \
  X(TEX_SCALARS, texScalars, 5)           \
  X(TEX_TETS, texTets, 6)

#define PTVR_BINDING_CONSTANT(glslName, name, value) inline constexpr unsigned name = value;
PTVR_BINDINGS(PTVR_BINDING_CONSTANT)
#undef PTVR_BINDING_CONSTANT

struct Entry {
  const char* glslName;  // "PTVR_BINDING_SSBO_POSITIONS"
  unsigned value;
};
#define PTVR_BINDING_ENTRY(glslName, name, value) Entry{"PTVR_BINDING_" #glslName, value},
inline constexpr Entry all[] = {PTVR_BINDINGS(PTVR_BINDING_ENTRY)};
#undef PTVR_BINDING_ENTRY

}  // namespace ptvr::binding
