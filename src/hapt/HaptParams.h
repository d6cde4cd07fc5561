#pragma once
// The parameters `--renderer hapt` takes (RendererOptions::params: interp, integrate,
// cull, projection), declared once beside their parse into HaptConfig. The declaration is built from
// the same table the parser reads, and each default is HaptConfig's own, so a new value
// is one line of that table (and a word in the description).
#include <memory>
#include <string_view>

#include "hapt/HaptRenderer.h"
#include "render/RendererParams.h"

namespace ptvr {

// What HaptRenderer takes: registered with it (renderers/Builtin.cpp).
const RendererParams& haptParams();

// `options` as a HaptConfig (backend, sorter, params). Throws Error naming the option at
// fault and listing the valid keys or values (checkParams).
HaptConfig haptConfig(const RendererOptions& options);

// The declared value names of a mode ("exact", "ppi", ...), from the same tables: the
// shader variant's name (hapt/HaptVariant.h) spells the modes with them.
std::string_view valueName(HaptInterpolation interpolation);
std::string_view valueName(HaptIntegration integration);
std::string_view valueName(HaptProjection projection);

// The registry's factory for "hapt".
std::unique_ptr<Renderer> makeHaptRenderer(const RendererOptions& options);

}  // namespace ptvr
