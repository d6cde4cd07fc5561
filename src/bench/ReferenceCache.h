#pragma once
// Reference images of `ptvr bench`, cached under DIR/cache/<hash>.exr by a hash of all
// that determines them: the mesh and q files (path, size, modification time), format,
// time step, array, transfer-function nodes and unit distance, the camera (its options
// with %.17g numbers and the view-up of the view matrix), the image size, kReferenceVersion, and, only when the
// scene has them, the iso-surfaces with their light and volume off. Beside each
// image, <hash>.json holds the key text and the seconds the reference took.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "core/Image.h"
#include "io/FileIdentity.h"
#include "render/Scene.h"

namespace ptvr::bench {

// Bump when the reference renderer's output changes, so old caches are not reused.
inline constexpr int kReferenceVersion = 1;

using io::FileIdentity;

struct ReferenceInputs {
  FileIdentity mesh, q;
  std::string format;
  int timeStep = 0;
  std::string array;  // the name of the mapped array
};

// The canonical text the hash is taken of (one "key: value" line each).
std::string referenceKeyText(const ReferenceInputs& inputs, const Scene& scene);
// 16 lower-case hex digits of fnv1a64(referenceKeyText(...)).
std::string referenceHash(const ReferenceInputs& inputs, const Scene& scene);

struct CachedReference {
  ImageRGBA image;
  double seconds = 0;  // what rendering it took when it was made
};

class ReferenceCache {
public:
  explicit ReferenceCache(std::string folder) : folder_(std::move(folder)) {}
  std::string imagePath(const std::string& hash) const;
  // The cached image when both files exist, the key text matches (no hash collision)
  // and the size is right; otherwise nothing.
  std::optional<CachedReference> load(const std::string& hash, const std::string& keyText,
                                      int width, int height) const;
  void store(const std::string& hash, const std::string& keyText, const CachedReference& ref) const;

private:
  std::string folder_;
};

}  // namespace ptvr::bench
