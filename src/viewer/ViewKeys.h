#pragma once
// The keys `set KEY VALUE` takes, in a script and from the panel: the view's own (tf,
// sorter, renderer, opacity, moving, iso, light, volume, loop) and every parameter a
// renderer declares (RendererRegistry::Entry::params), generated from that declaration,
// so that a parameter a renderer adds can be set, and is checked, without the viewer
// changing. GL-free: a script is checked before any window opens.
#include <map>
#include <string>
#include <vector>

#include "render/Renderer.h"

namespace ptvr::viewer {

using RendererEntries = std::map<std::string, RendererRegistry::Entry>;

// The keys any renderer declares, in the order the renderers, by name, declare them; each
// once (a key two renderers share is one key).
std::vector<std::string> declaredKeys(const RendererEntries& renderers);

// tf, sorter, renderer, the declared parameters (in the order the renderers, by name,
// declare them; each once), opacity, moving, iso, light, volume, loop.
std::vector<std::string> setKeys(const RendererEntries& renderers);

// The values any renderer declares for parameter `key` (empty when none declares it).
std::vector<std::string> declaredValues(const RendererEntries& renderers, const std::string& key);

// What can be checked of `set key value` without a view: a known key; on or off; an
// --iso or --light text; a positive opacity scale; a value some renderer declares for a
// parameter. Throws Error "set: unknown key 'k'; valid: ..." or "set KEY: ..." (a value
// that needs the view, such as a sorter or preset name, is checked when it is set).
void checkSet(const RendererEntries& renderers, const std::string& key, const std::string& value);

// `set opacity` text to the scale; Error names set opacity.
double parseOpacityScale(const std::string& text);
// on -> true, off -> false; Error names `set key`.
bool parseOnOff(const std::string& key, const std::string& text);

}  // namespace ptvr::viewer
