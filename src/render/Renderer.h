#pragma once
// The renderer interface: a strategy that turns a Scene into a premultiplied float
// image. Renderers are created by name from RendererRegistry (`--renderer NAME`).
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "bricks/BrickBudget.h"
#include "core/Image.h"
#include "render/FrameStats.h"
#include "render/RendererParams.h"
#include "render/Scene.h"

namespace ptvr {

// Options shared by the renderers that need a GL context or threads; each renderer
// reads what it needs and ignores the rest.
struct RendererOptions {
  std::string backend = "egl";  // egl | osmesa
  std::string sorter;           // empty = the renderer's default
  int threads = 0;              // 0 = OpenMP default
  bool progress = false;        // a progress bar on stderr for long renders
  // Renderer-specific modes by name (e.g. "interp" -> "exact"), as the renderer declared
  // them (render/RendererParams.h); RendererRegistry::create() rejects keys and values
  // not declared with an Error that lists the valid ones. A key not given takes its
  // declared default.
  ParamValues params;
  // Bricks (--brick-cells, --gpu-memory): when given, create() wraps the renderer in a
  // BrickedRenderer (render/BrickedRenderer.h) that draws the mesh brick by brick.
  bricks::BudgetOptions bricks;
  bool operator==(const RendererOptions&) const = default;
};

class Renderer {
public:
  virtual ~Renderer() = default;
  virtual std::string name() const = 0;
  // Renders the scene; fills `stats` with per-phase times and counters.
  virtual ImageRGBA render(const Scene& scene, FrameStats& stats) = 0;
};

// `--renderer auto` (the default): the renderer a plain run draws with, chosen by the
// chooser that registered the renderers (renderers/DefaultChoice.h) from the options given
// and the GL device, with the reason `--stats` prints.
inline constexpr const char* kAutoRenderer = "auto";
struct RendererChoice {
  std::string renderer;
  std::string why;
};

class RendererRegistry {
public:
  using Factory = std::function<std::unique_ptr<Renderer>(const RendererOptions&)>;
  using Chooser = std::function<RendererChoice(const RendererOptions&)>;
  struct Entry {
    std::string description;
    Factory factory;
    // The sorter used when RendererOptions::sorter is empty; empty when the renderer
    // takes no sorter (any registered sorter name is accepted otherwise).
    std::string defaultSorter;
    // The parameters it takes through RendererOptions::params (its mode axes: CLI
    // options, bench axes, viewer combos are made from these).
    RendererParams params;
    bool usesSorter() const { return !defaultSorter.empty(); }
  };
  static RendererRegistry& instance();
  // Throws Error when `params` is not a usable declaration (checkDeclaration).
  void add(const std::string& name, std::string description, Factory factory,
           std::string defaultSorter = {}, RendererParams params = {});
  // Throws Error listing the valid names when `name` is unknown, and (checkParams) when
  // options.params holds a key or value the renderer did not declare.
  std::unique_ptr<Renderer> create(const std::string& name, const RendererOptions& options) const;
  // The entry and the declared parameters of `name`; throw Error listing the valid names
  // when `name` is unknown.
  const Entry& entry(const std::string& name) const;
  const RendererParams& params(const std::string& name) const { return entry(name).params; }
  std::vector<std::string> names() const;
  const std::map<std::string, Entry>& entries() const { return entries_; }

  // What `auto` stands for with these options. Without a chooser: the first of hapt,
  // reference, or any registered renderer. Throws Error when the options given belong to
  // renderers that cannot be one (e.g. two renderers' parameters).
  void setChooser(Chooser chooser) { chooser_ = std::move(chooser); }
  RendererChoice choose(const RendererOptions& options) const;

private:
  std::map<std::string, Entry> entries_;
  Chooser chooser_;
};

}  // namespace ptvr
