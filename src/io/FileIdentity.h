#pragma once
// What identifies a file's contents cheaply: its absolute path, size and modification
// time. What is derived from a file and kept (bench's reference images, the brick cache)
// is keyed on it, so that a changed file is noticed without reading it.
#include <cstdint>
#include <string>

namespace ptvr::io {

struct FileIdentity {
  std::string path;  // absolute, normalised; empty for "no file"
  std::uintmax_t size = 0;
  std::int64_t mtimeNs = 0;
  bool operator==(const FileIdentity&) const = default;
};

// Throws Error naming the file when it cannot be read; "" gives an empty identity.
// `who` starts the message ("bench", "--brick-cache").
FileIdentity identifyFile(const std::string& path, const std::string& who);

}  // namespace ptvr::io
