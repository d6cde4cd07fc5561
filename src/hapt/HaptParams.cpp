#include "hapt/HaptParams.h"

#include <functional>
#include <span>
#include <string_view>

#include "core/Error.h"

namespace ptvr {

namespace {

template <class T>
struct Choice {
  std::string_view name;
  T value;
};

// The values of each parameter and what they set; the order is the one --help and the
// bench list.
constexpr Choice<HaptInterpolation> kInterp[] = {
    {"exact", HaptInterpolation::Exact},
    {"hapt", HaptInterpolation::Hapt},
};
constexpr Choice<HaptIntegration> kIntegrate[] = {
    {"ppi", HaptIntegration::Ppi},
    {"table", HaptIntegration::PsiTable},
    {"preint", HaptIntegration::Preint},
    {"preint-whole", HaptIntegration::PreintWhole},
    {"linear", HaptIntegration::Linear},
};
// The name a table gives `value` (every value of the enums has its row).
template <class T, std::size_t N>
std::string_view nameOf(const Choice<T> (&table)[N], T value) {
  for (const auto& c : table)
    if (c.value == value) return c.name;
  return "?";
}

constexpr Choice<HaptProjection> kProjection[] = {
    {"gs", HaptProjection::Gs},
    {"compute", HaptProjection::Compute},
    {"cpu", HaptProjection::Cpu},
};
constexpr Choice<bool> kCull[] = {
    {"on", true},
    {"off", false},
};

// One declared parameter and where its value lands in HaptConfig.
struct Param {
  RendererParam declared;
  std::function<void(HaptConfig&, const std::string&)> apply;
};

template <class T, std::size_t N>
Param choice(std::string key, std::string description, const Choice<T> (&table)[N],
             T HaptConfig::*field) {
  RendererParam d{std::move(key), {}, {}, std::move(description)};
  // The default is HaptConfig's initializer, so it is stated once; one missing from the
  // table leaves defaultValue empty, which checkDeclaration refuses at registration.
  const T byDefault = HaptConfig{}.*field;
  for (const auto& c : table) {
    d.values.emplace_back(c.name);
    if (c.value == byDefault) d.defaultValue = c.name;
  }
  const std::span<const Choice<T>> choices(table);
  return {std::move(d), [choices, field](HaptConfig& config, const std::string& value) {
            for (const auto& c : choices)
              if (c.name == value) config.*field = c.value;
          }};
}

const std::vector<Param>& params() {
  static const std::vector<Param> all = {
      choice("interp",
             "how the thick vertex's values reach each fragment: exact (a per-pixel ray "
             "through the tetrahedron) or hapt (interpolated in screen space as HAPT does)",
             kInterp, &HaptConfig::interpolation),
      choice("integrate",
             "segment integration: ppi (partial pre-integration, Psi evaluated in the "
             "shader), table (Psi from a 512x512 table), preint (the classic pre-integration "
             "table over front scalar, back scalar and length, rebuilt when the transfer "
             "function changes, its scalar axis through every breakpoint, one fetch per piece "
             "between breakpoints), preint-whole (the table on a uniform axis, one fetch per "
             "segment: faster, less exact on sharp transfer functions), linear (average tau)",
             kIntegrate, &HaptConfig::integration),
      choice("cull",
             "on leaves out, before sorting and drawing, cells whose scalar range has zero "
             "opacity under the transfer function (and holds no iso-value) and blocks of "
             "cells outside the view frustum; off draws all",
             kCull, &HaptConfig::cull),
      choice("projection",
             "where cells are projected: gs (a geometry shader per cell), compute (a compute "
             "pass writes the projected cells in drawing order, drawn as plain triangles) or "
             "cpu (the same on the CPU threads); compute and cpu take --interp exact only",
             kProjection, &HaptConfig::projection),
  };
  return all;
}

}  // namespace

const RendererParams& haptParams() {
  static const RendererParams declared = [] {
    RendererParams out;
    for (const auto& p : params()) out.push_back(p.declared);
    return out;
  }();
  return declared;
}

std::string_view valueName(HaptInterpolation interpolation) { return nameOf(kInterp, interpolation); }
std::string_view valueName(HaptIntegration integration) { return nameOf(kIntegrate, integration); }
std::string_view valueName(HaptProjection projection) { return nameOf(kProjection, projection); }

HaptConfig haptConfig(const RendererOptions& options) {
  // Also checked by RendererRegistry::create(); here too, for callers that make the
  // renderer directly.
  checkParams("hapt", haptParams(), options.params);
  HaptConfig config;
  config.backend = options.backend;
  if (!options.sorter.empty()) config.sorter = options.sorter;
  for (const auto& p : params())
    if (const auto it = options.params.find(p.declared.key); it != options.params.end())
      p.apply(config, it->second);
  if (config.projection != HaptProjection::Gs && config.interpolation != HaptInterpolation::Exact)
    throw Error("--projection " + std::string(valueName(config.projection)) +
                " projects the exact path only: it takes --interp exact, not --interp " +
                std::string(valueName(config.interpolation)) + " (renderer 'hapt')");
  return config;
}

std::unique_ptr<Renderer> makeHaptRenderer(const RendererOptions& options) {
  return std::make_unique<HaptRenderer>(haptConfig(options));
}

}  // namespace ptvr
