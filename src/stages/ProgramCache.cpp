#include "stages/ProgramCache.h"

namespace ptvr {

const Program& ProgramCache::get(const std::string& variant,
                                 const std::function<ProgramDesc()>& describe) {
  auto it = programs_.find(variant);
  if (it != programs_.end()) return it->second;
  return programs_.emplace(variant, Program::build(describe())).first->second;
}

}  // namespace ptvr
