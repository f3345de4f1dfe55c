// paper_models.h — the paper's Table 1/2 models as found in ../shared/data/models.
#pragma once

#include <filesystem>
#include <string>

namespace interlock::bench {

struct PaperModel {
  const char* name;
  const char* file;
  int resolution;     // the paper's grid, longest axis
  const char* grid;   // the paper's grid
  int disconnected, tiny, total_before, full, internal, boundary, total_after;  // Table 2
};

inline constexpr PaperModel kPaperModels[] = {
    {"Duck", "duck.obj", 11, "9x10x11", 2, 16, 547, 146, 270, 260, 530},
    {"Bimba", "bimba.obj", 11, "10x11x7", 3, 15, 425, 75, 206, 202, 408},
    {"Max Planck", "max_planck.obj", 11, "7x11x8", 1, 18, 364, 80, 170, 176, 346},
    {"Bunny", "bunny.obj", 12, "12x12x9", 4, 32, 536, 116, 224, 276, 500},
    {"Rabbit", "rabbit.off", 16, "7x16x8", 0, 17, 533, 123, 260, 256, 516},
    {"Buddha (head)", "buddha_head.obj", 16, "11x16x11", 24, 25, 1096, 381, 665, 402, 1067},
};

inline std::string models_dir() {
  const std::filesystem::path p = std::filesystem::path(INTERLOCK_SOURCE_DIR) / ".." / "shared" / "data" / "models";
  return std::filesystem::is_directory(p) ? p.string() : std::string();
}

}  // namespace interlock::bench
