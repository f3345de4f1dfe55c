// pipeline_write.cpp — stage 13 of the pipeline: the output folder (parts in assembled
// position and in their print poses, parts.3mf, assembly.glb, preview.png, assembly.json),
// written whole or not at all.
#include <algorithm>
#include <future>

#include "detail/sha256.h"
#include "interlock/output_folder.h"
#include "interlock/parallel.h"
#include "interlock/pipeline.h"
#include "interlock/render_preview.h"
#include "io/three_mf.h"
#include "io/write_glb.h"
#include "io/write_png.h"
#include "io/write_stl.h"

namespace interlock {

Status write_outputs(PipelineResult& r, const PipelineOptions& options, const std::function<void(const char*)>& done) {
  // 13. The output folder: part_NN.stl in assembled position, assembly.json; all or nothing.
  if (!options.output_dir.empty()) {
    // parts.3mf (the print poses on their plates, objects named like the files) is written
    // and read back beside the other files (6.8 s of the 8.4 s this stage took on the
    // 1M-triangle Buddha head).
    std::vector<io::ThreeMfObject> objects;
    for (int k = 1; k <= r.parts.layout.part_count; ++k) {
      const std::string& file = r.part_files[size_t(k - 1)];
      objects.push_back({file.substr(0, file.rfind('.')), r.print_poses[size_t(k - 1)].mesh,
                         r.plates.parts[size_t(k - 1)].offset});
    }
    auto plates_file = std::async(worker_count() > 1 ? std::launch::async : std::launch::deferred,
                                  [&objects] { return io::three_mf_bytes(objects); });
    if (auto sha = detail::sha256_file(options.input)) r.input_sha256 = *sha;
    r.peak_rss_kib = peak_rss_kib();
    std::vector<OutputFile> files;
    for (int k = 1; k <= r.parts.layout.part_count; ++k)
      files.push_back({r.part_files[size_t(k - 1)],
                       io::binary_stl(r.cut.parts[size_t(k - 1)].mesh, "interlock part " + std::to_string(k))});
    for (int k = 1; k <= r.parts.layout.part_count; ++k)
      files.push_back({"print/" + r.part_files[size_t(k - 1)],
                       io::binary_stl(r.print_poses[size_t(k - 1)].mesh, "interlock part " + std::to_string(k) + " print pose")});
    const size_t plates_at = files.size();  // parts.3mf's place in the list
    {
      // assembly.glb (assembled, one colour per part, the disassembly animated) and
      // preview.png (the parts drawn apart along their removal directions).
      const Vec3 size = r.input.bbox_mm.size();
      const double longest = std::max({size.x, size.y, size.z});
      std::vector<io::GlbPart> glb;
      std::vector<PreviewPart> preview;
      for (int k = 1; k <= r.parts.layout.part_count; ++k) {
        const int d = r.parts.layout.directions[size_t(k - 1)];
        Vec3 dir;
        if (d >= 0) dir[d >> 1] = (d & 1) ? -1 : 1;
        const std::string& file = r.part_files[size_t(k - 1)];
        glb.push_back({file.substr(0, file.rfind('.')), &r.cut.parts[size_t(k - 1)].mesh, part_colour(k), dir * (1.5 * longest)});
        preview.push_back({&r.cut.parts[size_t(k - 1)].mesh, part_colour(k), dir * (0.3 * longest)});
      }
      INTERLOCK_TRY(std::string glb_bytes, io::assembly_glb(glb));
      files.push_back({"assembly.glb", std::move(glb_bytes)});
      INTERLOCK_TRY(std::string png, io::png_bytes(render_preview(preview)));
      files.push_back({"preview.png", std::move(png)});
    }
    files.push_back({"assembly.json", assembly_document(r, options) + "\n"});
    INTERLOCK_TRY(std::string plates_bytes, plates_file.get());
    files.insert(files.begin() + std::ptrdiff_t(plates_at), OutputFile{"parts.3mf", std::move(plates_bytes)});
    if (Status st = write_output_folder(options.output_dir, files, options.force); !st) return st;
    r.written = true;
    r.output_dir = options.output_dir;
    done("write");
  }
  r.peak_rss_kib = peak_rss_kib();
  return Ok{};
}

}  // namespace interlock
