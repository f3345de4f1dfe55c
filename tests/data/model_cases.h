// model_cases.h — the shared models and the settings the data tests run them at.
#pragma once

#include <ostream>

namespace interlock::test {

struct ModelCase {
  const char* file;
  int resolution;  // voxels along the longest side
  int parts;
};

inline void PrintTo(const ModelCase& m, std::ostream* os) { *os << m.file; }

// Table 1: the paper's grid (longest axis) and part count; then the rest of
// ../shared/data/models at settings that give each a real internal volume.
inline constexpr ModelCase kModelCases[] = {
    {"duck.obj", 11, 6},      {"bimba.obj", 11, 8},       {"max_planck.obj", 11, 10}, {"bunny.obj", 12, 12},
    {"rabbit.off", 16, 16},   {"buddha_head.obj", 16, 20}, {"duck.glb", 11, 6},       {"ball.off", 12, 10},
    {"pumpkin.obj", 12, 10},  {"vase.obj", 12, 6},        {"torus.stl", 16, 6},       {"ring.obj", 16, 6},
    {"fertility.off", 28, 6},
    {"fixed_top.ply", 48, 3},  // a 10 mm plate: only a fine grid has internal voxels
};

inline std::string model_case_name(const ModelCase& m) {
  std::string n = m.file;
  for (char& c : n)
    if (c == '.') c = '_';
  return n;
}

}  // namespace interlock::test
