// Saliency on the Stanford bunny lands on its ears: the top quarter of its height holds
// 16% of the vertices but far more of the most salient 5%.
#include <gtest/gtest.h>

#include <algorithm>

#include "interlock/load_mesh.h"
#include "interlock/mesh_saliency.h"
#include "support/fixtures.h"

namespace interlock {
namespace {

TEST(SaliencyModels, BunnyEarsAreSalient) {
  const std::string dir = test::shared_data_dir();
  if (dir.empty()) GTEST_SKIP() << "../shared/data is absent";
  auto loaded = load_mesh(dir + "/models/bunny.obj", {});
  ASSERT_TRUE(loaded);
  const TriMesh& m = loaded.value().mesh;
  const MeshSaliency s = compute_mesh_saliency(m, {});
  std::vector<float> sorted = s.per_vertex;
  std::sort(sorted.begin(), sorted.end());
  const float top5 = sorted[sorted.size() * 95 / 100];
  const Box3 b = bounding_box(m.vertices);
  const double ears_from = b.min.y + 0.75 * (b.max.y - b.min.y);  // y is up in this model
  double all = 0, salient = 0, in_ears = 0, salient_in_ears = 0;
  for (size_t v = 0; v < m.vertices.size(); ++v) {
    const bool ear = m.vertices[v].y > ears_from;
    all += 1;
    in_ears += ear;
    if (s.per_vertex[v] >= top5) {
      salient += 1;
      salient_in_ears += ear;
    }
  }
  EXPECT_LT(in_ears / all, 0.2);
  EXPECT_GT(salient_in_ears / salient, 2.0 * in_ears / all)
      << salient_in_ears / salient << " of the top 5% in the ear band, against " << in_ears / all << " of all";
}

}  // namespace
}  // namespace interlock
