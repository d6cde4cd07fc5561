// ReadOptions::firstArrayOnly on Exodus II: the node variables nobody asked for are not
// read. The test writes a one-tetrahedron Exodus file with two node variables, then
// retypes the second one's netCDF variable (vals_nod_var2) from double to char in the
// file header, so that reading its values fails inside netCDF (NC_ECHAR): a full read
// fails, a first-only read never touches it. (Corrupting the values would not do:
// netCDF zero-fills a short read, and any double is a value.)
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string>

#include <gtest/gtest.h>
#include <vtk_exodusII.h>

#include "core/Error.h"
#include "io/MeshReader.h"
#include "TestFiles.h"

namespace ptvr {
namespace {

// Writes the file with exodusII; false (and a message) when the library refuses.
bool writeTwoVariableExodus(const std::string& path, std::string& why) {
  int cpuWordSize = 8, ioWordSize = 8;
  // Classic netCDF (not HDF5): the header patch below needs its layout.
  const int exo = ex_create(path.c_str(), EX_CLOBBER, &cpuWordSize, &ioWordSize);
  if (exo < 0) {
    why = "ex_create failed";
    return false;
  }
  const double x[4] = {0, 1, 0, 0}, y[4] = {0, 0, 1, 0}, z[4] = {0, 0, 0, 1};
  const int conn[4] = {1, 2, 3, 4};
  const double good[4] = {0.5, 1.5, 2.5, 3.5}, other[4] = {9, 9, 9, 9};
  const double time = 0.0;
  const char* names[2] = {"good", "bad"};
  const bool ok = ex_put_init(exo, "two node variables", 3, 4, 1, 1, 0, 0) >= 0 &&
                  ex_put_coord(exo, x, y, z) >= 0 &&
                  ex_put_block(exo, EX_ELEM_BLOCK, 1, "TETRA", 1, 4, 0, 0, 0) >= 0 &&
                  ex_put_conn(exo, EX_ELEM_BLOCK, 1, conn, nullptr, nullptr) >= 0 &&
                  ex_put_variable_param(exo, EX_NODAL, 2) >= 0 &&
                  ex_put_variable_names(exo, EX_NODAL, 2, const_cast<char**>(names)) >= 0 &&
                  ex_put_time(exo, 1, &time) >= 0 &&
                  ex_put_var(exo, 1, EX_NODAL, 1, 1, 4, good) >= 0 &&
                  ex_put_var(exo, 1, EX_NODAL, 2, 1, 4, other) >= 0;
  ex_close(exo);
  if (!ok) why = "an exodusII call failed";
  return ok;
}

std::uint32_t be32(const std::string& d, std::size_t at) {
  return std::uint32_t(static_cast<unsigned char>(d[at])) << 24 |
         std::uint32_t(static_cast<unsigned char>(d[at + 1])) << 16 |
         std::uint32_t(static_cast<unsigned char>(d[at + 2])) << 8 |
         std::uint32_t(static_cast<unsigned char>(d[at + 3]));
}

// In a classic netCDF header, a variable entry is: name (length, bytes padded to 4),
// ndims, dimids, attribute list (tag, count, attributes), nc_type, vsize, begin. Finds
// `name`'s entry and sets its nc_type to NC_CHAR (2). The variable has no attributes
// (exodusII writes none on vals_nod_varN), so the attribute list is ABSENT (0, 0).
bool retypeToChar(const std::string& path, const std::string& name, std::string& why) {
  std::string d;
  {
    std::ifstream in(path, std::ios::binary);
    d.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  if (d.compare(0, 3, "CDF") != 0) {
    why = "not a classic netCDF file";
    return false;
  }
  std::string key(4, '\0');
  key[3] = char(name.size());
  key += name;
  const std::size_t at = d.find(key);
  if (at == std::string::npos) {
    why = "no variable " + name + " in the header";
    return false;
  }
  std::size_t p = at + 4 + (name.size() + 3) / 4 * 4;
  const std::uint32_t ndims = be32(d, p);
  p += 4 + 4 * ndims;
  if (be32(d, p + 4) != 0) {
    why = name + " has attributes";
    return false;
  }
  p += 8;
  if (be32(d, p) != 6) {  // NC_DOUBLE
    why = name + " is not stored as double";
    return false;
  }
  d[p + 3] = 2;  // NC_CHAR
  std::ofstream(path, std::ios::binary | std::ios::trunc) << d;
  return true;
}

TEST(FirstArrayExodusTest, UnaskedNodeVariableIsNotRead) {
  const std::string path = (test::scratchDir() / "two_vars.ex2").string();
  std::string why;
  ASSERT_TRUE(writeTwoVariableExodus(path, why)) << why;
  // Before the patch both read.
  EXPECT_EQ(readMesh(path).arrays.size(), 2u);
  ASSERT_TRUE(retypeToChar(path, "vals_nod_var2", why)) << why;

  EXPECT_ERROR_WITH(readMesh(path), "readExodus", "two_vars.ex2", "Could not read nodal result variable bad");
  test::expectOnlyArray(test::readFirstArrayOnly(path), "good", {0.5f, 1.5f, 2.5f, 3.5f});
  ReadOptions o;
  o.arrays = {"bad"};
  EXPECT_ERROR_WITH(readMesh(path, o), "readExodus", "two_vars.ex2");
}

}  // namespace
}  // namespace ptvr
