#pragma once
// Transfer functions from ParaView colour-map preset JSON, as files or as the presets
// shipped inside ptvr (presets/*.json, embedded at build time). A preset gives RGBPoints
// [x, r, g, b, ...] and Points [x, opacity, midpoint, sharpness, ...], as one object or
// the list ParaView exports; without "Points" the opacity is ParaView's default, a ramp
// from 0 to 1 over the RGBPoints range. The nodes become a TransferFunction the way VTK
// interpolates them (TransferFunction::fromVtkNodes, core).
#include <string>
#include <vector>

#include "core/TransferFunction.h"

namespace ptvr {

// Reads a ParaView preset JSON file; `name` picks one preset from a list file (empty:
// the first). Throws Error naming the file and the key at fault.
TransferFunction readParaViewPreset(const std::string& path, const std::string& name = {});
// Parses preset JSON text as readParaViewPreset does; `source` names it in messages.
TransferFunction parseParaViewPreset(const std::string& text, const std::string& source,
                                     const std::string& name = {});

// A shipped preset by name ("default", "viridis" or "viridis.json", ...), or a file path.
TransferFunction loadTransferFunction(const std::string& nameOrPath);
// The shipped presets' names (without ".json"), sorted.
std::vector<std::string> shippedPresetNames();
// True when `name` names a shipped preset ("viridis" or "viridis.json"), which
// loadTransferFunction reads from the embedded presets rather than from a file.
bool isShippedPreset(const std::string& name);

}  // namespace ptvr
