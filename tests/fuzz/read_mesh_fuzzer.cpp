// read_mesh_fuzzer.cpp — libFuzzer harness for one reader (the extension is FUZZ_EXT):
// the bytes become a file of that type and go through the only door from files into the
// program (io::read_mesh_file: prechecks, OpenMesh or tinygltf, our importer). Any result
// is fine; a crash, a sanitizer report, a hang or an allocation past the RSS limit is not.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <string>

#include "io/read_mesh_file.h"

namespace {

std::string scratch_path() {
  const char* dir = std::getenv("TMPDIR");
  return std::string(dir ? dir : "/tmp") + "/interlock-fuzz-" + std::to_string(getpid()) + "." FUZZ_EXT;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::string path = scratch_path();
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) return 0;
  if (size > 0) std::fwrite(data, 1, size, f);
  std::fclose(f);
  auto read = interlock::io::read_mesh_file(path);
  if (read) {
    // Touch what a reader returns: every index must be usable by the validation that follows.
    volatile double sink = 0;
    for (const auto& p : read.value().mesh.vertices) sink = sink + p.x;
    (void)sink;
  }
  return 0;
}
