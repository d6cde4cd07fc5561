#pragma once
// VTK XML unstructured grids (.vtu). The common case (one piece of appended raw data,
// zlib or not, all tetrahedra) is decoded by ptvr itself (io/VtuAppendedReader.h), about
// 3x faster; everything else through vtkXMLUnstructuredGridReader: one or more pieces,
// any encoding VTK reads. Both give the same mesh, and the same error on a bad file. The
// reader notes say which decoder read it ("decoder: ..."). With firstArrayOnly only the
// first array is decoded (VTK's array selection). Internal to ptvr_io: the "vtu" row of
// io/MeshFormats.cpp.
#include <string>
#include <vector>

#include "core/TetMesh.h"
#include "io/MeshReader.h"

class vtkDataArraySelection;

namespace ptvr::io {

// The point arrays a VTK XML reader (.vtu, .pvtu and its pieces) decodes, as `options`
// ask: the named ones (a component name such as "V_X" also enables its vector "V"), or
// with firstArrayOnly the first that is not bookkeeping (its name is returned; "" when
// every array stays enabled). `available` gets the file's array names, before selection.
std::string selectPointArrays(vtkDataArraySelection* selection, const ReadOptions& options,
                              std::vector<std::string>& available);

// Reads the file, without finishMesh() (readMesh runs it): ptvr's decoder, else VTK's.
TetMesh readVtu(const std::string& path, const ReadOptions& options);
// Through VTK alone (the fallback; tests and the load benchmark compare the two).
TetMesh readVtuWithVtk(const std::string& path, const ReadOptions& options);

// NumberOfPoints and NumberOfCells against the file's size, allowing zlib's best ratio
// (~1032:1) when the file is compressed.
void checkVtuHeader(const std::string& path, double size, const std::string& head);

}  // namespace ptvr::io
