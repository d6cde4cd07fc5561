#pragma once
// Mesh files -> TetMesh. One entry point, readMesh(), that picks a reader by the file's
// extension (or ReadOptions::format) from a closed list; an unknown extension or format
// name is an Error that lists the supported ones.
//
// Formats: one row each in io/MeshFormats.cpp (name as ReadOptions::format takes it,
// extensions, content sniff, header check, reader); supportedFormats() lists them, and
// each reader's header (io/VtuReader.h, io/OffReader.h, ...) says what it reads.
//
// What a TetMesh from readMesh() holds:
// - tetrahedra only. Hexahedra, voxels, wedges and pyramids are split into tetrahedra
//   so that shared faces stay conforming (structured grids: the alternating 5-tet
//   split; unstructured cells: VTK's ordered triangulator, which triangulates a shared
//   quad the same way from both sides). Tetrahedra are copied as they are, with their
//   orientation and repeated vertices (describeMesh() reports those). Any other cell
//   type (triangles, quads, lines, quadratic cells, polyhedra, ...) is an Error that
//   counts the offending cells per type.
// - positions via TetMesh::setWorldPositions (double world coordinates in the file).
// - point arrays as float. A vector array `V` becomes its magnitude `V` plus the
//   components `V_X`, `V_Y`, `V_Z`; other multi-component arrays become `name_0`,
//   `name_1`, ... Cell arrays are not read.
// - PLOT3D with a q file: Density, StagnationEnergy, Momentum (and its components),
//   Pressure; iblank 0 blanks a point (io/Plot3dReader.h).
// - Exodus II: every node variable of the chosen time step (or the asked ones);
//   TetMesh::times lists the time values of all steps.
// - readerNotes: what the file held and what was done to it ("cells in file: ...",
//   "37,479 hexahedra split into 187,395 tetrahedra", VTK warnings).
//
// Every error is a ptvr::Error naming the file (and the line for .off and ASCII .inp,
// the cell or vertex for data errors); VTK's own error output is captured, not printed.
// Bad input (io/InputChecks.h): a file whose first bytes say it is another format, counts
// that disagree with the data or the file size, indices out of range, non-finite
// coordinates or values, an empty mesh are errors; repeated-vertex cells, faces shared
// by more than two cells, coincident and unused vertices are "warning: ..." notes.
// ReadOptions::sanitize repairs what can be repaired instead.
#include <string>
#include <vector>

#include "core/TetMesh.h"

namespace ptvr {

struct ReadOptions {
  std::string format;      // "" = by extension; else a format name (supportedFormats())
  std::string qFile;       // PLOT3D solution file (--q); when set, the mesh is PLOT3D
  std::vector<std::string> arrays;  // point arrays to load; empty = all (or see below)
  // With `arrays` empty: load only the array that --array defaults to, the mesh's
  // arrays[0] as a full read would produce it (the file's first numeric point array that
  // is no reader bookkeeping; a vector V yields V, its magnitude, and V_X, V_Y, V_Z), name
  // and values bit for bit. The others are not read from the file where the format
  // allows: vtu (VTK's array selection; a first array that yields nothing numeric, such
  // as a string array, falls back to reading all), Exodus (point result array status),
  // ASCII .inp (the other columns are split but not parsed or stored). PLOT3D computes no
  // Pressure (function 110), but VTK's reader reads the whole q file and derives
  // Density, StagnationEnergy and Momentum; legacy .vtk and binary .inp are read whole
  // (vtkDataReader parses a skipped attribute to get past it) and the rest is dropped.
  // readerNotes says "point arrays loaded: 1 of N ...". With `sanitize`, the repairs
  // compare only the loaded array (as with --array), so merges may differ from a full
  // read's. For commands that map one array (render, bench, play); info, convert and
  // view need every array.
  bool firstArrayOnly = false;
  int timeStep = 0;        // Exodus / multi-step: which step to load
  // --sanitize: drop cells using non-finite vertices, merge coincident vertices, drop
  // repeated-vertex and duplicate cells, remove unused vertices, and say so in
  // readerNotes (io/InputChecks.h). Off: those are errors (non-finite) or warnings.
  bool sanitize = false;
};

TetMesh readMesh(const std::string& path, const ReadOptions& options = {});

// The format names readMesh() accepts, each with its extensions, for --help, e.g.
// "vtu (.vtu)".
std::vector<std::string> supportedFormats();

// The format readMesh() would use for `path` with `options` (a row of io/MeshFormats.cpp:
// --format, else --q's PLOT3D, else the extension); throws Error listing the supported
// formats when it cannot tell.
std::string detectFormat(const std::string& path, const ReadOptions& options = {});

}  // namespace ptvr
