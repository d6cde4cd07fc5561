#include "cli/Options.h"

#include <algorithm>

#include "core/Error.h"
#include "core/JoinNames.h"
#include "io/TransferFunctionFile.h"
#include "sort/Sorter.h"

namespace ptvr::cli {

namespace {

// One `--KEY` option per parameter any registered renderer declares (a key two renderers
// share is one option whose help gives both), filled into view.rendererParams only when
// given. The value is checked against the chosen renderer's declaration when the renderer
// is made (RendererRegistry::create), which names the valid ones.
void addRendererParamOptions(CLI::App& app, scene::ViewOptions& view, const char* group) {
  struct Option {
    std::string key;
    std::vector<std::pair<std::string, const RendererParam*>> declared;  // renderer, its declaration
  };
  std::vector<Option> options;  // in declaration order, renderers by name
  for (const auto& [renderer, entry] : RendererRegistry::instance().entries())
    for (const RendererParam& p : entry.params) {
      auto it = std::find_if(options.begin(), options.end(), [&](const Option& o) { return o.key == p.key; });
      if (it == options.end()) it = options.insert(options.end(), Option{p.key, {}});
      it->declared.emplace_back(renderer, &p);
    }
  for (const Option& o : options) {
    const std::string name = "--" + o.key;
    if (app.get_option_no_throw(name))
      throw Error("addViewOptions: a renderer declares the parameter '" + o.key + "', but " + name +
                  " is already an option of `" + app.get_name() + "`");
    // The value list is the option's type name; a key that renderers share lists each
    // renderer's values too, as they may differ.
    std::string help;
    std::vector<std::string> values;
    for (const auto& [renderer, p] : o.declared) {
      if (!help.empty()) help += "; ";
      help += renderer;
      if (o.declared.size() > 1) help += " (" + joinNames(p->values, "|") + ")";
      help += ": " + p->description + " (default " + p->defaultValue + ")";
      for (const auto& v : p->values)
        if (std::find(values.begin(), values.end(), v) == values.end()) values.push_back(v);
    }
    app.add_option_function<std::string>(
           name, [&view, key = o.key](const std::string& value) { view.rendererParams[key] = value; },
           help)
        ->type_name(joinNames(values, "|"))
        ->group(group);
  }
}

}  // namespace

void addMeshOptions(CLI::App& app, scene::MeshOptions& mesh) {
  app.add_option("mesh", mesh.path,
                 "Mesh file (" + joinNames(supportedFormats()) + "); for PLOT3D the xyz file")
      ->required();
  app.add_option("--q", mesh.qFile, "PLOT3D solution (q) file; makes the mesh PLOT3D");
  app.add_option("--format", mesh.format, "Override the format guessed from the extension");
  app.add_option("--array", mesh.array, "Point scalar array to map (default: the first one)");
  app.add_option("--time-step", mesh.timeStep, "Time step to load from multi-step files")
      ->check(CLI::NonNegativeNumber);
  app.add_flag("--sanitize", mesh.sanitize,
               "Repair bad input instead of refusing it: drop cells using vertices with NaN/Inf "
               "coordinates or values, merge coincident vertices with equal values, drop cells "
               "that repeat a vertex or duplicate another, remove unused vertices (counts in "
               "`ptvr info`'s reader notes)");
}

void addBrickOptions(CLI::App& app, bricks::BudgetOptions& budget) {
  const char* group = "Bricks";
  app.add_option("--brick-cells", budget.brickCells,
                 "Cut the mesh into bricks (disjoint boxes, cells clipped exactly at their faces) of "
                 "at most N cells each")
      ->check(CLI::PositiveNumber)->group(group);
  app.add_option("--gpu-memory", budget.gpuMemory,
                 "Cut the mesh into bricks that each fit SIZE of GPU memory (e.g. 256M, 1.5G; "
                 "cells and vertices counted as the GL renderers store them)")
      ->type_name("SIZE")->group(group);
}

void addViewOptions(CLI::App& app, scene::ViewOptions& view) {
  addMeshOptions(app, view.mesh);
  auto& c = view.camera;
  const char* cam = "Camera (vtkCamera semantics)";
  app.add_option("--azimuth", c.azimuth, "Rotate about the view-up through the focal point (degrees)")
      ->group(cam);
  app.add_option("--elevation", c.elevation,
                 "Rotate about direction x view-up (degrees), then orthogonalize the view-up")
      ->group(cam);
  app.add_option("--zoom", c.zoom, "Divide the view angle (or parallel scale) by Z")
      ->check(CLI::PositiveNumber)->group(cam);
  app.add_option("--camera-position", c.position, "Explicit camera position x,y,z")->group(cam);
  app.add_option("--focal-point", c.focalPoint, "Explicit focal point x,y,z")->group(cam);
  app.add_option("--view-up", c.viewUp, "Explicit view-up x,y,z")->group(cam);
  app.add_option("--view-angle", c.viewAngle, "Vertical view angle in degrees (default 30)")
      ->check(CLI::Range(0.01, 179.0))->group(cam);
  app.add_flag("--parallel", c.parallel, "Orthographic projection")->group(cam);
  app.add_option("--parallel-scale", c.parallelScale,
                 "Half the view height in world units (default: bounds radius)")
      ->check(CLI::PositiveNumber)->group(cam);
  app.add_option("--clipping-range", c.clippingRange,
                 "near,far distances along the view direction (default: fit the bounds)")
      ->group(cam);

  auto& t = view.tf;
  const char* tfg = "Transfer function";
  app.add_option("--tf", t.tf,
                 "ParaView colour-map preset JSON file, or a shipped preset (" +
                     joinNames(shippedPresetNames()) +
                     "); shipped presets are fitted to the array's range")
      ->capture_default_str()->group(tfg);
  app.add_option("--scalar-range", t.scalarRange, "lo,hi: rescale the transfer function to this range")
      ->group(tfg);
  app.add_option("--unit-distance", t.unitDistance,
                 "Opacity a means attenuation a/D per world unit (VTK's unstructured-grid "
                 "mappers); default: bounds diagonal / cbrt(cells)")
      ->check(CLI::PositiveNumber)->group(tfg);

  const char* isog = "Iso-surfaces";
  app.add_option("--iso", view.iso.iso,
                 "Iso-surfaces of the mapped array: v1[:colour[:opacity]],v2,... (any number; "
                 "colour a name or #rrggbb, default from a palette; opacity in [0,1], default 1)")
      ->group(isog);
  app.add_option("--light", view.iso.light,
                 "Light for the iso-surfaces: headlight (at the camera) or x,y,z (world "
                 "position), optionally :ambient,diffuse,specular,shininess; or none (the "
                 "surfaces' own colour, unshaded: no gradients are computed)")
      ->capture_default_str()->group(isog);
  app.add_option("--volume", view.iso.volume,
                 "on: the volume and the iso-surfaces; off: the iso-surfaces alone")
      ->capture_default_str()->check(CLI::IsMember({"on", "off"}))->group(isog);

  const char* out = "Output";
  app.add_option("--size", view.size, "Image size W,H")->capture_default_str()->group(out);
  app.add_option("--background", view.background, "Background r,g,b in [0,1] for PNG output")
      ->capture_default_str()->group(out);
  view.renderer = scene::defaultRenderer();
  std::string renderers;
  for (const auto& [n, e] : RendererRegistry::instance().entries())
    renderers += "\n    " + n + ": " + e.description;
  app.add_option("--renderer", view.renderer, "Renderer:" + renderers)
      ->capture_default_str()->group(out);
  app.add_option("--backend", view.rendererOptions.backend, "Headless GL backend: egl or osmesa")
      ->capture_default_str()->group(out);
  std::vector<std::string> defaults;
  for (const auto& [n, e] : RendererRegistry::instance().entries())
    if (e.usesSorter()) defaults.push_back(e.defaultSorter + " for " + n);
  app.add_option("--sorter", view.rendererOptions.sorter,
                 "Visibility sorter for renderers that draw in order: " + joinNames(sorterNames()) +
                     " (default: " + (defaults.empty() ? "none" : joinNames(defaults)) + ")")
      ->group(out);
  app.add_option("--threads", view.rendererOptions.threads, "CPU threads (0 = all cores)")
      ->check(CLI::NonNegativeNumber)->group(out);
  app.add_flag("--stats", view.stats, "Print what the frame did (phases, counters)")->group(out);
  // Last, so that a parameter named like a shared option is caught.
  addRendererParamOptions(app, view, out);
}

}  // namespace ptvr::cli
