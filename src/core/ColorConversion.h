#pragma once
// Colour conversions with the constants of vtkMath (sRGB primaries, D65 white as
// vtkMath writes it: 0.9505, 1.000, 1.089), so that colours interpolated in Lab, HSV or
// Msh come out as VTK's vtkColorTransferFunction makes them. GL-free, VTK-free.
#include <glm/vec3.hpp>

namespace ptvr::color {

glm::dvec3 rgbToXyz(glm::dvec3 rgb);
// Out of gamut, as vtkMath::XYZToRGB: the brightest channel scaled down to 1, negatives
// clipped to 0.
glm::dvec3 xyzToRgb(const glm::dvec3& xyz);
glm::dvec3 xyzToLab(const glm::dvec3& xyz);
glm::dvec3 labToXyz(const glm::dvec3& lab);
inline glm::dvec3 rgbToLab(const glm::dvec3& rgb) { return xyzToLab(rgbToXyz(rgb)); }
inline glm::dvec3 labToRgb(const glm::dvec3& lab) { return xyzToRgb(labToXyz(lab)); }
// Hue, saturation, value in [0,1] (vtkMath::RGBToHSV, HSVToRGB).
glm::dvec3 rgbToHsv(const glm::dvec3& rgb);
glm::dvec3 hsvToRgb(const glm::dvec3& hsv);

}  // namespace ptvr::color
