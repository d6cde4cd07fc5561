#pragma once
// One entry of a time series (io/Series.h): what a .pvd's DataSet, a numbered file or an
// array of one file contributes.
#include <string>

namespace ptvr {

struct SeriesStep {
  double time = 0;
  std::string path;   // the file that holds the step
  std::string array;  // the array name in that file
  int line = 0;       // .pvd: the line of its DataSet element (0 otherwise)
};

}  // namespace ptvr
