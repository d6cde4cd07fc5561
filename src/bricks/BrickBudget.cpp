#include "bricks/BrickBudget.h"

#include <cctype>
#include <cmath>
#include <cstdlib>

#include "core/Error.h"

namespace ptvr::bricks {

std::size_t parseByteSize(const std::string& option, const std::string& text) {
  auto bad = [&](const std::string& why) {
    return Error(option + ": '" + text + "' " + why +
                 " (a size in bytes such as 4096, 64K, 256M or 1.5G; K, M, G, T are powers of 1024)");
  };
  const char* begin = text.c_str();
  char* end = nullptr;
  const double number = std::strtod(begin, &end);
  if (end == begin || !std::isfinite(number) || number < 0) throw bad("is not a size");
  std::string unit(end);
  for (char& c : unit) c = char(std::toupper(static_cast<unsigned char>(c)));
  static constexpr struct {
    const char* prefix;
    double scale;
  } kUnits[] = {{"", 1}, {"K", 1024.0}, {"M", 1024.0 * 1024}, {"G", 1024.0 * 1024 * 1024},
                {"T", 1024.0 * 1024 * 1024 * 1024}};
  for (const auto& u : kUnits) {
    const std::string p = u.prefix;
    if (unit == p || unit == p + "B" || (!p.empty() && unit == p + "IB")) {
      const double bytes = std::floor(number * u.scale);
      if (bytes < 1) throw bad("is zero bytes");
      return std::size_t(bytes);
    }
  }
  throw bad("has an unknown unit '" + std::string(end) + "'");
}

Budget makeBudget(const BudgetOptions& options) {
  if (options.brickCells && options.gpuMemory)
    throw Error("--brick-cells and --gpu-memory both size the bricks: give one of them");
  Budget b;
  if (options.brickCells) {
    if (*options.brickCells == 0) throw Error("--brick-cells: a brick needs at least one cell, not 0");
    b.limit = double(*options.brickCells);
    b.description = std::to_string(*options.brickCells) + " cells (--brick-cells)";
  } else if (options.gpuMemory) {
    const std::size_t bytes = parseByteSize("--gpu-memory", *options.gpuMemory);
    // A lone tetrahedron with its own four vertices is the smallest brick, and half the
    // resident bytes must hold one.
    if (double(bytes) < 2 * GpuFootprint::bytes(1, 4))
      throw Error("--gpu-memory: " + *options.gpuMemory + " is less than two cells need (" +
                  std::to_string(int(2 * GpuFootprint::bytes(1, 4))) + " bytes)");
    b.perCell = GpuFootprint::kPerCell;
    b.perVertex = GpuFootprint::kPerVertex;
    b.resident = double(bytes);
    b.limit = double(bytes) / 2;
    b.description = std::to_string(bytes) + " GPU bytes resident (--gpu-memory " + *options.gpuMemory +
                    "; bricks of at most half that)";
  } else {
    b.description = "none (one brick)";
  }
  return b;
}

}  // namespace ptvr::bricks
