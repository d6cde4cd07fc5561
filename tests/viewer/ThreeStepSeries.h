#pragma once
// A three-step .pvd for the viewer's series tests: steps 0 and 1 are the bundled mesh,
// step 2 a file that does not exist (a step that fails to load).
#include <filesystem>
#include <fstream>
#include <string>

namespace ptvr::viewer::test {

// Writes <test output>/viewer/<folder>/three.pvd and returns its path.
inline std::string writeThreeStepPvd(const std::string& folder) {
  const auto dir = std::filesystem::path(PTVR_TEST_OUTPUT) / "viewer" / folder;
  std::filesystem::create_directories(dir);
  const auto mesh = std::filesystem::path(PTVR_SOURCE_DIR) / "meshes" / "post.vtk";
  const auto path = dir / "three.pvd";
  std::ofstream out(path);
  out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n<Collection>\n"
      << "<DataSet timestep=\"0\" file=\"" << mesh.string() << "\"/>\n"
      << "<DataSet timestep=\"0.5\" file=\"" << mesh.string() << "\"/>\n"
      << "<DataSet timestep=\"1\" file=\"" << (dir / "missing.vtu").string() << "\"/>\n"
      << "</Collection>\n</VTKFile>\n";
  return path.string();
}

}  // namespace ptvr::viewer::test
