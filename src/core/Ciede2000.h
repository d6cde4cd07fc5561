#pragma once
// VTK's "Lab/CIEDE2000" colour interpolation (ParaView presets call it "CIELAB"):
// between two colours VTK follows the shortest path under the CIEDE2000 colour
// difference through a 17×17×17 grid of RGB colours (each colour joined to its 26
// neighbours), and interpolates in Lab along that path by the fraction of its length
// (Zeyen, Post, Hagen, Ahrens, Rogers & Bujack 2018, "Color Interpolation for
// Non-Euclidean Color Spaces", SciVis short papers). Both ends are first snapped to the
// nearest grid colour, as vtkColorTransferFunction does, so a piece starts and ends on
// grid colours, not on the nodes' own. GL-free, VTK-free.
#include <vector>

#include <glm/vec3.hpp>

namespace ptvr::ciede2000 {

// The CIE ΔE 2000 difference of two Lab colours (Sharma, Wu & Dalal 2005, with
// k_L = k_C = k_H = 1).
double deltaE(const glm::dvec3& lab1, const glm::dvec3& lab2);

// The grid colour nearest to `rgb` (each channel rounded to a multiple of 1/16).
glm::dvec3 snap(const glm::dvec3& rgb);

// The shortest path from snap(a) to snap(b) and the colour at a fraction of it.
class ColorPath {
public:
  ColorPath(const glm::dvec3& a, const glm::dvec3& b);
  // t in [0,1] (clamped): Lab-linear between the path's grid colours, which sit at their
  // fractions of the path's length.
  glm::dvec3 at(double t) const;
  std::size_t size() const { return rgb_.size(); }

private:
  std::vector<glm::dvec3> rgb_;
  std::vector<double> fraction_;  // ascending, 0 .. 1
};

}  // namespace ptvr::ciede2000
