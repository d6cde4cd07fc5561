#pragma once
// Shader variant → linked program: each variant (a renderer's name for one set of files
// and #defines, e.g. HAPT's "4 exact ppi perspective") is compiled and linked once, on
// first use, and kept for the renderer's lifetime (a compile costs seconds on llvmpipe).
#include <cstddef>
#include <functional>
#include <map>
#include <string>

#include "gl/Program.h"

namespace ptvr {

class ProgramCache {
public:
  // The program of `variant`, built from describe() the first time it is asked for.
  // Build errors throw (gl/Program.h names the files and the defines) and cache nothing.
  const Program& get(const std::string& variant, const std::function<ProgramDesc()>& describe);
  std::size_t size() const { return programs_.size(); }

private:
  std::map<std::string, Program> programs_;
};

}  // namespace ptvr
