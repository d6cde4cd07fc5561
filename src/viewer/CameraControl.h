#pragma once
// Mouse and script camera moves for the viewer, GL-free: a turntable orbit as in
// ParaView (azimuth about the view-up, elevation about the horizontal axis, both through
// the focal point), pan in the view plane and zoom, all through Camera's vtkCamera
// operations so that the result is again a plain Camera that `ptvr render` reproduces
// from the options scene/ViewArgs.h writes.
#include "core/Bounds.h"
#include "core/Camera.h"

namespace ptvr::viewer {

// Degrees of rotation per window width (or height) dragged. ParaView's trackball uses
// 10 * 20 / size = 200 degrees per full window.
inline constexpr double kOrbitDegreesPerWindow = 200.0;

// Turntable orbit: azimuth, then elevation, then orthogonalizeViewUp() (VTK's order, so
// the view-up stays perpendicular to the direction after every step).
void orbit(Camera& camera, double azimuthDegrees, double elevationDegrees);

// Moves position and focal point together in the view plane by dx of the view's width
// and dy of its height, measured at the focal plane, so that the scene appears to move
// by (dx, dy) of the window (+x right, +y up). `aspect` = width / height.
void pan(Camera& camera, double dx, double dy, double aspect);

// Camera::zoom(factor) (view angle or parallel scale divided by factor), limited so that
// the view angle stays inside [kMinViewAngle, kMaxViewAngle] as `--view-angle` requires.
// Returns the factor actually applied.
inline constexpr double kMinViewAngle = 0.01, kMaxViewAngle = 179.0;
double zoom(Camera& camera, double factor);

// The view height in world units at the focal plane.
double viewHeightAtFocalPlane(const Camera& camera);

}  // namespace ptvr::viewer
