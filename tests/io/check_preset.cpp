// ptvr_check_preset FILE: exits 1 listing what ParaView would reject in a preset file
// (tests/common/ParaViewPresetFormat.h); the viewer's scripted tests run it on the files
// `tf save` writes.
#include <fstream>
#include <iostream>
#include <sstream>

#include "../common/ParaViewPresetFormat.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: ptvr_check_preset FILE\n";
    return 2;
  }
  std::ifstream in(argv[1], std::ios::binary);
  if (!in) {
    std::cerr << argv[1] << ": cannot open\n";
    return 1;
  }
  std::stringstream text;
  text << in.rdbuf();
  const auto bad = ptvr::test::paraViewPresetProblems(text.str());
  for (const auto& b : bad) std::cerr << argv[1] << ": " << b << "\n";
  if (bad.empty()) std::cout << argv[1] << ": a preset ParaView 5.11 accepts\n";
  return bad.empty() ? 0 : 1;
}
