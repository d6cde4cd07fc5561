#include "io/FileIdentity.h"

#include <chrono>
#include <filesystem>

#include "core/Error.h"

namespace ptvr::io {

FileIdentity identifyFile(const std::string& path, const std::string& who) {
  namespace fs = std::filesystem;
  FileIdentity id;
  if (path.empty()) return id;
  std::error_code ec;
  const fs::path abs = fs::absolute(path, ec).lexically_normal();
  id.path = ec ? path : abs.string();
  id.size = fs::file_size(path, ec);
  if (ec) throw Error(who + ": cannot read " + path + ": " + ec.message());
  const auto t = fs::last_write_time(path, ec);
  if (ec) throw Error(who + ": cannot read the modification time of " + path + ": " + ec.message());
  id.mtimeNs = std::int64_t(
      std::chrono::duration_cast<std::chrono::nanoseconds>(t.time_since_epoch()).count());
  return id;
}

}  // namespace ptvr::io
