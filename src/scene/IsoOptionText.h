#pragma once
// The text of `--iso` and `--light` (and of the viewer's `set iso` / `set light`, and a
// bench scene's "iso" and "light"): parsed into the iso-surfaces and the light of
// core/IsoSurface.h, and iso-surfaces written back as text that parses to the same.
#include <string>
#include <vector>

#include "core/IsoSurface.h"

namespace ptvr {

// Parses `--iso` text: "v1[:colour[:opacity]],v2[:colour[:opacity]],…". A colour is a
// name (white, black, red, green, blue, yellow, cyan, magenta, orange, gray) or hex
// (#rrggbb or rrggbb); without one, surfaces take the colours of a fixed palette in
// order (isoPaletteColor). Opacity defaults to 1. Throws Error naming `option` and the
// item at fault.
std::vector<IsoSurface> parseIsoSurfaces(const std::string& option, const std::string& text);
// Parses `--light`: "headlight", or "x,y,z" (a point light at that world position),
// optionally followed by ":ambient,diffuse,specular,shininess"; or "none": no lighting,
// the surfaces show their own colour (ambient 1, diffuse 0, specular 0).
Light parseLight(const std::string& option, const std::string& text);
// "v:#rrggbb:opacity,…" that parseIsoSurfaces reads back to the same surfaces.
std::string formatIsoSurfaces(const std::vector<IsoSurface>& surfaces);

}  // namespace ptvr
