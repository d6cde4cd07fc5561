#pragma once
// A renderer declaration for the viewer's GL-free tests: "gpu" declares hapt's three
// parameters and takes a sorter, "cpu" declares none. No factory: nothing is created.
#include "viewer/ViewKeys.h"

namespace ptvr::viewer::test {

inline RendererEntries testRenderers() {
  RendererEntries e;
  e["gpu"] = RendererRegistry::Entry{
      "a renderer with parameters", nullptr, "radix",
      {{"interp", {"exact", "hapt"}, "exact", ""},
       {"integrate", {"ppi", "table", "preint", "linear"}, "ppi", ""},
       {"cull", {"on", "off"}, "on", ""}}};
  e["cpu"] = RendererRegistry::Entry{"a renderer without any", nullptr, "", {}};
  return e;
}

}  // namespace ptvr::viewer::test
