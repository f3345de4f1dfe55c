// input_solids.cpp — a model of several separate solids: which of them count, and the
// error that refuses such a model before the search.
#include <algorithm>
#include <string>

#include "interlock/format_mm.h"
#include "interlock/pipeline.h"

namespace interlock {

size_t separate_solids(const MeshReport& input) {
  size_t n = 0;
  for (const MeshReport::Solid& s : input.solids) n += s.volume_mm3 >= kSeparateSolidFraction * input.volume_mm3;
  return n;
}

std::string separate_solids_message(const MeshReport& input, const std::array<double, 3>& build_volume_mm) {
  const size_t n = separate_solids(input);
  std::string sizes;
  const size_t listed = std::min<size_t>(n, 3);
  for (size_t i = 0; i < listed; ++i)
    sizes += (i == 0 ? "" : i + 1 == listed && n == listed ? " and " : ", ") +
             format_size(input.solids[i].bbox_mm.size()) + " mm";
  if (n > listed) sizes += ", ...";
  size_t fit = 0;
  for (size_t i = 0; i < n; ++i) fit += fits_build_volume_whole(input.solids[i].bbox_mm.size(), build_volume_mm);
  std::string what = input.path + ": the model is " + std::to_string(n) + " separate solids (" + sizes +
                     "); interlocking parts are made of one solid: save each in a file of its own";
  if (fit == n) return what + (n == 2 ? " (both fit the build volume as they are)" : " (each fits the build volume as it is)");
  if (fit == 0) return what + " and split each";
  return what + " and split those that do not fit (" + std::to_string(fit) + " of them " +
         (fit == 1 ? "fits the build volume as it is)" : "fit the build volume as they are)");
}

}  // namespace interlock
