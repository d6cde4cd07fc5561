#pragma once
// Checks on what a frame or a reader reported: FrameStats counters and notes, and
// TetMesh::readerNotes. Shared by the renderer, iso and io tests.
#include <string>

#include <gtest/gtest.h>

#include "core/TetMesh.h"
#include "render/FrameStats.h"

namespace ptvr::test {

// The counter's value; a missing counter is a test failure (and -1).
inline double counter(const FrameStats& stats, const std::string& name) {
  for (const auto& [key, value] : stats.counters)
    if (key == name) return value;
  ADD_FAILURE() << "no counter '" << name << "'";
  return -1;
}

// True when some note contains `text`.
inline bool hasNote(const FrameStats& stats, const std::string& text) {
  for (const auto& n : stats.notes)
    if (n.find(text) != std::string::npos) return true;
  return false;
}

// True when some reader note of the mesh contains `text`.
inline bool hasNote(const TetMesh& mesh, const std::string& text) {
  for (const auto& n : mesh.readerNotes)
    if (n.find(text) != std::string::npos) return true;
  return false;
}

// The mesh's reader notes, one per line, for failure messages.
inline std::string allNotes(const TetMesh& mesh) {
  std::string s;
  for (const auto& n : mesh.readerNotes) s += "\n  " + n;
  return s;
}

}  // namespace ptvr::test
