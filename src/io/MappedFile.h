#pragma once
// A file's bytes, memory-mapped read-only (POSIX mmap): reading a large mesh costs no copy,
// and a reader that declines a file (io/VtuAppendedReader.h) has read only what it looked
// at. Internal to ptvr_io.
#include <cstddef>
#include <string>
#include <string_view>

namespace ptvr::io {

class MappedFile {
public:
  // Maps `path`; !ok() when it cannot be opened or mapped (an empty file maps to no bytes
  // and is ok()).
  explicit MappedFile(const std::string& path);
  ~MappedFile();
  MappedFile(const MappedFile&) = delete;
  MappedFile& operator=(const MappedFile&) = delete;

  bool ok() const { return ok_; }
  std::string_view bytes() const { return {static_cast<const char*>(data_), size_}; }

private:
  void* data_ = nullptr;
  std::size_t size_ = 0;
  bool ok_ = false;
};

}  // namespace ptvr::io
