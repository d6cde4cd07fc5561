#pragma once
// The renderers built into ptvr, registered with RendererRegistry by name, with their
// descriptions, default sorters and declared parameters. A module above the renderers
// (render/ keeps only the interface they implement), linked by the front ends.

namespace ptvr {

// Registers every built-in renderer; idempotent. Explicit rather than static
// initialisers, so that static-library linking cannot silently drop a registration.
void registerBuiltinRenderers();

}  // namespace ptvr
