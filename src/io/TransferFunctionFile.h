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
#include "core/TransferFunctionNodes.h"

namespace ptvr {

// Reads a ParaView preset JSON file; `name` picks one preset from a list file (empty:
// the first). Throws Error naming the file and the key at fault.
TransferFunction readParaViewPreset(const std::string& path, const std::string& name = {});
// Parses preset JSON text as readParaViewPreset does; `source` names it in messages.
TransferFunction parseParaViewPreset(const std::string& text, const std::string& source,
                                     const std::string& name = {});

// The same, as the nodes the preset stores (what the viewer's editor edits); the
// functions above are these followed by TransferFunctionNodes::build().
TransferFunctionNodes readParaViewPresetNodes(const std::string& path, const std::string& name = {});
TransferFunctionNodes parseParaViewPresetNodes(const std::string& text, const std::string& source,
                                               const std::string& name = {});
TransferFunctionNodes loadTransferFunctionNodes(const std::string& nameOrPath);

// The nodes as a ParaView preset: a one-element list, as ParaView's "Export" writes it,
// with Name, ColorSpace (HSVWrap: "HSV" and "HSVWrap": 1), RGBPoints [x, r, g, b, ...]
// and Points [x, opacity, midpoint, sharpness, ...], every number exact (it reads back
// to the same double). parseParaViewPresetNodes reads it back equal.
std::string formatParaViewPreset(const TransferFunctionNodes& nodes);
// Writes formatParaViewPreset to `path` atomically (a temporary renamed over it). Throws
// Error naming the file when it cannot be written, or when the nodes could not be read
// back (no nodes, x decreasing, values outside their ranges).
void writeParaViewPreset(const TransferFunctionNodes& nodes, const std::string& path);

// A shipped preset by name ("default", "viridis" or "viridis.json", ...), or a file path.
TransferFunction loadTransferFunction(const std::string& nameOrPath);
// The shipped presets' names (without ".json"), sorted.
std::vector<std::string> shippedPresetNames();
// True when `name` names a shipped preset ("viridis" or "viridis.json"), which
// loadTransferFunction reads from the embedded presets rather than from a file.
bool isShippedPreset(const std::string& name);

}  // namespace ptvr
