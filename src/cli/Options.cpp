#include "cli/Options.h"

#include <algorithm>

#include "core/Error.h"
#include "core/JoinNames.h"
#include "io/MeshReader.h"
#include "scene/OptionTable.h"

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

// One CLI11 option per row of the shared table (scene/OptionTable.h): a flag or an
// option whose text the row's parser reads; the parser's Error is the message.
template <class Target>
void addRows(CLI::App& app, Target& target, const std::vector<scene::OptionRow<Target>>& rows) {
  for (const auto& row : rows) {
    const std::string name = "--" + row.key;
    CLI::Option* option = nullptr;
    if (row.flag) {
      option = app.add_flag_function(name, [&target, set = row.set](std::int64_t) { set(target, ""); }, row.help);
    } else {
      option = app.add_option_function<std::string>(
          name, [&target, set = row.set](const std::string& text) { set(target, text); }, row.help);
      option->type_name(row.typeName);
      if (!row.defaultText.empty()) option->default_str(row.defaultText);
    }
    option->group(row.group);
  }
}

void addMeshOptions(CLI::App& app, scene::MeshOptions& mesh) {
  app.add_option("mesh", mesh.path,
                 "Mesh file (" + joinNames(supportedFormats()) + "); for PLOT3D the xyz file")
      ->required();
  addRows(app, mesh, scene::meshOptionRows());
}

void addBrickOptions(CLI::App& app, bricks::BudgetOptions& budget) {
  addRows(app, budget, scene::brickOptionRows());
}

void addViewOptions(CLI::App& app, scene::ViewOptions& view) {
  addMeshOptions(app, view.mesh);
  view.renderer = scene::defaultRenderer();
  addRows(app, view, scene::viewOptionRows());
  // Last, so that a parameter named like a shared option is caught.
  addRendererParamOptions(app, view, "Output");
}

}  // namespace ptvr::cli
