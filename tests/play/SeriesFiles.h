#pragma once
// Helpers for the play tests: a scratch folder, the test series (tests/io/SeriesFiles.h)
// and a scene to render them with.
#include <filesystem>

#include <gtest/gtest.h>

#include "core/Camera.h"
#include "core/TetMesh.h"
#include "io/TransferFunctionFile.h"
#include "render/Scene.h"

#include "../common/Scratch.h"
#include "../io/SeriesFiles.h"

namespace ptvr::test {

// A fresh folder for this test's files under PTVR_TEST_OUTPUT/play.
inline std::filesystem::path scratchDir() { return scratchDirFor("play"); }

// A view of the n³ grid that every test renders with: fixed camera and TF range.
inline Scene testScene(const TetMesh& mesh, std::size_t array, int size = 24) {
  Scene s;
  s.mesh = &mesh;
  s.array = array;
  s.width = s.height = size;
  s.camera = Camera::reset(mesh.bounds(), 1.0);
  s.camera.azimuth(30);
  s.camera.elevation(20);
  s.camera.orthogonalizeViewUp();
  s.camera.resetClippingRange(mesh.bounds());
  s.tf = loadTransferFunction("default");
  s.tf.rescale(0.0, 1.0);
  s.tf.setUnitDistance(1.0);
  return s;
}

}  // namespace ptvr::test
