#include "io/AvsUcdReader.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <unordered_map>

#include "core/Error.h"
#include "io/AvsUcdBinaryReader.h"
#include "io/InputChecks.h"
#include "io/LineScanner.h"
#include "io/MeshAssembly.h"
#include "io/NumberFormat.h"

namespace ptvr::io {
namespace {

struct UcdType {
  const char* name;
  int vtkType;
  int nodes;
};
// VTK cell type ids (vtkCellType.h), spelled out to keep VTK headers out of this file.
constexpr UcdType kUcdTypes[] = {
    {"pt", 1, 1},    {"line", 3, 2}, {"tri", 5, 3},   {"quad", 9, 4},
    {"tet", 10, 4},  {"pyr", 14, 5}, {"prism", 13, 6}, {"hex", 12, 8},
};
constexpr int kVtkPyramid = 14;

}  // namespace

TetMesh readAvsUcd(const std::string& path, const ReadOptions& options) {
  noTimeSteps(path, options);
  char first = 0;
  std::ifstream(path, std::ios::binary).get(first);
  if (first == 7) return readAvsUcdBinary(path, options);  // 7: the magic byte of binary UCD
  return readAvsUcdAscii(path, options);
}

TetMesh readAvsUcdAscii(const std::string& path, const ReadOptions& options) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error("readInp: " + path + ": cannot open the file");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return parseAvsUcdAsciiText(std::move(text), path, options);
}

namespace {

using NodeIndex = std::unordered_map<long long, std::int64_t>;  // node id -> 0-based point

// The node lines "id x y z" (`nodes` of them) into soup.points, and each id's point.
void readNodes(LineScanner& scan, std::size_t nodes, bool nonFinite, CellSoup& soup, NodeIndex& index) {
  // Storage grows with what the file holds, not with what the header claims (a node
  // line "id x y z" takes at least 8 bytes): a hostile header cannot ask for terabytes.
  const std::size_t room = scan.remaining() / 8 + 1;
  soup.points.reserve(std::min(nodes, room));
  index.reserve(std::min(nodes, room));
  std::vector<std::string_view> tok;
  for (std::size_t v = 0; v < nodes; ++v) {
    if (!scan.next(tok))
      scan.failAtEnd("expected " + withCommas(nodes) + " nodes, found " + withCommas(v));
    if (tok.size() != 4)
      scan.fail("node " + std::to_string(v) + ": expected \"id x y z\", found " +
                std::to_string(tok.size()) + " tokens");
    const long long id = scan.integer(tok[0], "node id");
    if (!index.emplace(id, std::int64_t(v)).second) scan.fail("node id " + std::to_string(id) + " appears twice");
    soup.points.push_back({scan.number(tok[1], "x", nonFinite), scan.number(tok[2], "y", nonFinite),
                           scan.number(tok[3], "z", nonFinite)});
  }
}

// The cell lines "id material type nodes..." (`nc` of them), in VTK's vertex order.
void readCells(LineScanner& scan, long long nc, const NodeIndex& index, CellSoup& soup) {
  std::vector<std::string_view> tok;
  for (long long c = 0; c < nc; ++c) {
    if (!scan.next(tok))
      scan.failAtEnd("expected " + withCommas(std::size_t(nc)) + " cells, found " +
                     withCommas(std::size_t(c)));
    if (tok.size() < 3) scan.fail("cell " + std::to_string(c) + ": expected \"id material type nodes...\"");
    const UcdType* type = nullptr;
    for (const auto& t : kUcdTypes)
      if (tok[2] == t.name) type = &t;
    if (!type)
      scan.fail("cell " + std::to_string(c) + " has type '" + std::string(tok[2]) +
                "'; AVS UCD types are pt, line, tri, quad, tet, pyr, prism, hex");
    if (tok.size() != std::size_t(3 + type->nodes))
      scan.fail("cell " + std::to_string(c) + " (" + type->name + ") needs " +
                std::to_string(type->nodes) + " nodes, found " + std::to_string(tok.size() - 3));
    std::int64_t ids[8];
    for (int k = 0; k < type->nodes; ++k) {
      const long long id = scan.integer(tok[std::size_t(3 + k)], "node id");
      const auto it = index.find(id);
      if (it == index.end())
        scan.fail("cell " + std::to_string(c) + " has node " + std::to_string(id) +
                  ", which the file does not define");
      ids[k] = it->second;
    }
    if (type->vtkType == kVtkPyramid) {  // AVS: apex, base; VTK: base, apex
      const std::int64_t apex = ids[0];
      for (int k = 0; k < 4; ++k) ids[k] = ids[k + 1];
      ids[4] = apex;
    }
    soup.types.push_back(type->vtkType);
    soup.connectivity.insert(soup.connectivity.end(), ids, ids + type->nodes);
    soup.offsets.push_back(std::int64_t(soup.connectivity.size()));
  }
}

// Node data as point arrays, named as the VTK readers name theirs: a vector V becomes V
// (its magnitude), V_X, V_Y, V_Z; other multi-component data name_0, name_1, ...
// `values` holds one column per component of `lengths`, in order.
void addComponents(const std::vector<std::string>& labels, const std::vector<int>& lengths,
                   const std::vector<std::vector<double>>& values, std::size_t nodes, CellSoup& soup) {
  std::size_t k = 0;
  for (std::size_t i = 0; i < labels.size(); ++i) {
    const int len = lengths[i];
    auto toFloat = [&](const std::vector<double>& d, std::string name) {
      PointArray a{std::move(name), std::vector<float>(d.size())};
      for (std::size_t v = 0; v < d.size(); ++v) a.values[v] = static_cast<float>(d[v]);
      soup.arrays.push_back(std::move(a));
    };
    if (len == 1) {
      toFloat(values[k], labels[i]);
    } else {
      if (len == 3) {
        std::vector<double> mag(nodes);
        for (std::size_t v = 0; v < mag.size(); ++v)
          mag[v] = std::sqrt(values[k][v] * values[k][v] + values[k + 1][v] * values[k + 1][v] +
                             values[k + 2][v] * values[k + 2][v]);
        toFloat(mag, labels[i]);
      }
      static const char* kAxis[3] = {"_X", "_Y", "_Z"};
      for (int c = 0; c < len; ++c) {
        std::string name = labels[i];
        if (len == 3) {
          name += kAxis[c];
        } else {
          name += '_';
          name += std::to_string(c);
        }
        toFloat(values[k + std::size_t(c)], name);
      }
    }
    k += std::size_t(len);
  }
}

// The node data block, "ncomp len1 len2 ...", ncomp lines "label, units", then nn lines
// "id values", into soup.arrays; returns the labels of all components in the file.
// firstArrayOnly: only the first component's columns are parsed and stored; the others
// are split into tokens (to check the line's shape) and left alone.
std::vector<std::string> readNodeData(LineScanner& scan, long long nn, long long nd, const NodeIndex& index,
                                      const ReadOptions& options, const std::string& where, CellSoup& soup) {
  const bool firstOnly = firstArrayOnly(options);
  const bool nonFinite = options.sanitize;
  const auto nodes = static_cast<std::size_t>(nn);
  std::vector<std::string_view> tok;
  if (!scan.next(tok)) scan.failAtEnd("expected the node data header \"ncomp len1 len2 ...\"");
  const long long ncomp = scan.integer(tok[0], "node data component count");
  if (ncomp < 1 || ncomp >= static_cast<long long>(tok.size()) || tok.size() != std::size_t(ncomp) + 1)
    scan.fail("node data header: expected \"ncomp\" followed by ncomp lengths");
  std::vector<int> lengths;
  long long total = 0;
  for (long long i = 0; i < ncomp; ++i) {
    const long long len = scan.integer(tok[std::size_t(1 + i)], "component length");
    if (len < 1 || len > 64) scan.fail("component length " + std::to_string(len) + " is out of range");
    lengths.push_back(int(len));
    total += len;
  }
  if (total != nd)
    scan.fail("node data lengths add up to " + std::to_string(total) + ", the header says " +
              std::to_string(nd));
  std::vector<std::string> labels;
  for (long long i = 0; i < ncomp; ++i) {
    std::string_view line;
    if (!scan.nextLine(line)) scan.failAtEnd("expected the label of node data component " + std::to_string(i));
    std::string label(line.substr(0, line.find(',')));
    while (!label.empty() && std::isspace(static_cast<unsigned char>(label.back()))) label.pop_back();
    labels.push_back(label.empty() ? "component" + std::to_string(i) : label);
  }
  // Each of the nn lines holds 1 + total tokens: more tokens than bytes left cannot be
  // there. Checked before allocating total x nn values (a hostile header).
  if (double(nn) * double(total + 1) > double(scan.remaining()) + 1.0)
    scan.fail("node data of " + std::to_string(total) + " values for each of " + withCommas(nodes) +
              " nodes cannot fit in the " + withCommas(scan.remaining()) +
              " bytes left: a truncated file or a wrong header");
  std::vector<std::string> componentsInFile = labels;
  if (firstOnly) labels.resize(1);
  const long long parsed = firstOnly ? lengths[0] : total;
  std::vector<std::vector<double>> values(static_cast<std::size_t>(parsed), std::vector<double>(nodes));
  std::vector<char> seen(nodes, 0);
  for (long long n = 0; n < nn; ++n) {
    if (!scan.next(tok))
      scan.failAtEnd("expected node data for " + withCommas(std::size_t(nn)) + " nodes, found " +
                     withCommas(std::size_t(n)));
    if (tok.size() != std::size_t(1 + total))
      scan.fail("node data: expected \"id\" and " + std::to_string(total) + " values, found " +
                std::to_string(tok.size()) + " tokens");
    const long long id = scan.integer(tok[0], "node id");
    const auto it = index.find(id);
    if (it == index.end()) scan.fail("node data for node " + std::to_string(id) + ", which the file does not define");
    if (seen[std::size_t(it->second)]) scan.fail("node data for node " + std::to_string(id) + " appears twice");
    seen[std::size_t(it->second)] = 1;
    for (long long k = 0; k < parsed; ++k)
      values[std::size_t(k)][std::size_t(it->second)] =
          scan.number(tok[std::size_t(1 + k)], "value", nonFinite);
  }
  for (std::size_t v = 0; v < seen.size(); ++v)
    if (!seen[v]) throw Error(where + ": vertex " + std::to_string(v) + " has no node data");
  addComponents(labels, lengths, values, nodes, soup);
  return componentsInFile;
}

}  // namespace

TetMesh parseAvsUcdAsciiText(std::string text, const std::string& path, const ReadOptions& options) {
  const std::string where = "readInp: " + path;
  if (const std::string other = sniffFormat(std::string_view(text).substr(0, 32)); !other.empty())
    throw Error(where + ": not an AVS UCD file: it starts like " + other + " (\"" +
                printable(std::string_view(text).substr(0, 16)) + "\")");
  LineScanner scan(std::move(text), where);
  const bool nonFinite = options.sanitize;

  std::vector<std::string_view> tok;
  if (!scan.next(tok)) scan.failAtEnd("no header line \"nnodes ncells nnodedata ncelldata nmodeldata\"");
  if (tok.size() != 5)
    scan.fail("expected the header \"nnodes ncells nnodedata ncelldata nmodeldata\" (5 integers), "
              "found " + std::to_string(tok.size()) + " tokens");
  const long long nn = scan.integer(tok[0], "node count");
  const long long nc = scan.integer(tok[1], "cell count");
  const long long nd = scan.integer(tok[2], "node data length");
  if (nn == 0 || nc == 0)
    scan.fail("the header says " + std::to_string(nn) + " nodes and " + std::to_string(nc) +
              " cells: the mesh is empty");
  if (nn < 0 || nn > 0xFFFFFFFFll) scan.fail("node count " + std::to_string(nn) + " is out of range");
  if (nc < 0) scan.fail("cell count " + std::to_string(nc) + " is out of range");
  if (nd < 0) scan.fail("node data length " + std::to_string(nd) + " is out of range");

  CellSoup soup;
  NodeIndex index;
  readNodes(scan, static_cast<std::size_t>(nn), nonFinite, soup, index);
  readCells(scan, nc, index, soup);
  std::vector<std::string> componentsInFile;
  if (nd > 0) componentsInFile = readNodeData(scan, nn, nd, index, options, where, soup);
  // Cell data and model data follow; ptvr renders point data only.
  TetMesh mesh = meshFromCells(soup, path, "AVS UCD ASCII (.inp)", options);
  noteFirstArrayOnly(mesh, options, componentsInFile, "");
  return mesh;
}

}  // namespace ptvr::io
