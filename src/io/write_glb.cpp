// write_glb.cpp — one buffer (positions and indices of every part, then the animation's
// times and translations), one mesh and node per part, one material per part.
#include "io/write_glb.h"

#include <tiny_gltf.h>

#include <algorithm>
#include <cstring>
#include <sstream>

namespace interlock::io {
namespace {

/// Appends raw bytes to the buffer (4-byte aligned) and a view of them; the view's index.
int add_view(tinygltf::Model& m, const void* data, size_t bytes, int target) {
  std::vector<unsigned char>& b = m.buffers[0].data;
  while (b.size() % 4) b.push_back(0);
  tinygltf::BufferView v;
  v.buffer = 0;
  v.byteOffset = b.size();
  v.byteLength = bytes;
  v.target = target;
  const auto* p = static_cast<const unsigned char*>(data);
  b.insert(b.end(), p, p + bytes);
  m.bufferViews.push_back(v);
  return int(m.bufferViews.size() - 1);
}

int add_accessor(tinygltf::Model& m, int view, int component, size_t count, int type, std::vector<double> lo = {},
                 std::vector<double> hi = {}) {
  tinygltf::Accessor a;
  a.bufferView = view;
  a.componentType = component;
  a.count = count;
  a.type = type;
  a.minValues = std::move(lo);
  a.maxValues = std::move(hi);
  m.accessors.push_back(a);
  return int(m.accessors.size() - 1);
}

}  // namespace

Result<std::string> assembly_glb(const std::vector<GlbPart>& parts, double seconds_per_part) {
  tinygltf::Model m;
  m.asset.version = "2.0";
  m.asset.generator = "interlock";
  m.buffers.emplace_back();
  tinygltf::Node root;
  root.name = "assembly";
  root.rotation = {-0.70710678118654752, 0, 0, 0.70710678118654752};  // z up -> y up
  root.scale = {0.001, 0.001, 0.001};                                  // mm -> m
  m.nodes.push_back(root);
  tinygltf::Animation anim;
  anim.name = "disassembly";
  for (size_t k = 0; k < parts.size(); ++k) {
    const GlbPart& p = parts[k];
    if (!p.mesh || p.mesh->triangles.empty()) return make_error(ErrorCode::Internal, "assembly.glb: part without a mesh");
    std::vector<float> pos;
    std::vector<double> lo(3, 1e300), hi(3, -1e300);
    for (const Vec3& v : p.mesh->vertices) {
      const double c[3] = {v.x, v.y, v.z};
      for (int a = 0; a < 3; ++a) {
        pos.push_back(float(c[a]));
        lo[size_t(a)] = std::min(lo[size_t(a)], double(float(c[a])));
        hi[size_t(a)] = std::max(hi[size_t(a)], double(float(c[a])));
      }
    }
    std::vector<uint32_t> idx;
    for (const auto& t : p.mesh->triangles)
      for (int32_t i : t) idx.push_back(uint32_t(i));
    const int pv = add_view(m, pos.data(), pos.size() * 4, TINYGLTF_TARGET_ARRAY_BUFFER);
    const int pa = add_accessor(m, pv, TINYGLTF_COMPONENT_TYPE_FLOAT, p.mesh->vertices.size(), TINYGLTF_TYPE_VEC3, lo, hi);
    const int iv = add_view(m, idx.data(), idx.size() * 4, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
    const int ia = add_accessor(m, iv, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, idx.size(), TINYGLTF_TYPE_SCALAR);
    tinygltf::Material mat;
    mat.name = p.name;
    mat.pbrMetallicRoughness.baseColorFactor = {p.rgb[0], p.rgb[1], p.rgb[2], 1.0};
    mat.pbrMetallicRoughness.metallicFactor = 0.0;
    mat.pbrMetallicRoughness.roughnessFactor = 0.7;
    m.materials.push_back(mat);
    tinygltf::Primitive prim;
    prim.attributes["POSITION"] = pa;
    prim.indices = ia;
    prim.material = int(m.materials.size() - 1);
    prim.mode = TINYGLTF_MODE_TRIANGLES;
    tinygltf::Mesh mesh;
    mesh.name = p.name;
    mesh.primitives.push_back(prim);
    m.meshes.push_back(mesh);
    tinygltf::Node node;
    node.name = p.name;
    node.mesh = int(m.meshes.size() - 1);
    m.nodes.push_back(node);
    const int node_index = int(m.nodes.size() - 1);
    m.nodes[0].children.push_back(node_index);
    // The part rests until its turn, moves out during [k, k+1] * T, and stays out.
    if (p.exit.x == 0 && p.exit.y == 0 && p.exit.z == 0) continue;
    const float t0 = float(double(k) * seconds_per_part), t1 = float(double(k + 1) * seconds_per_part);
    const float times[3] = {0.0f, t0, t1};
    const float moves[9] = {0, 0, 0, 0, 0, 0, float(p.exit.x), float(p.exit.y), float(p.exit.z)};
    const size_t keys = k == 0 ? 2 : 3;
    const float* tp = k == 0 ? times + 1 : times;
    const float* mp = k == 0 ? moves + 3 : moves;
    const int tv = add_view(m, tp, keys * 4, 0);
    const int ta = add_accessor(m, tv, TINYGLTF_COMPONENT_TYPE_FLOAT, keys, TINYGLTF_TYPE_SCALAR, {double(tp[0])},
                                {double(tp[keys - 1])});
    const int mv = add_view(m, mp, keys * 12, 0);
    const int ma = add_accessor(m, mv, TINYGLTF_COMPONENT_TYPE_FLOAT, keys, TINYGLTF_TYPE_VEC3);
    tinygltf::AnimationSampler s;
    s.input = ta;
    s.output = ma;
    s.interpolation = "LINEAR";
    anim.samplers.push_back(s);
    tinygltf::AnimationChannel ch;
    ch.sampler = int(anim.samplers.size() - 1);
    ch.target_node = node_index;
    ch.target_path = "translation";
    anim.channels.push_back(ch);
  }
  if (!anim.channels.empty()) m.animations.push_back(anim);
  m.buffers[0].data.resize((m.buffers[0].data.size() + 3) / 4 * 4, 0);
  tinygltf::Scene scene;
  scene.name = "interlock";
  scene.nodes = {0};
  m.scenes.push_back(scene);
  m.defaultScene = 0;
  std::ostringstream out;
  tinygltf::TinyGLTF gltf;
  if (!gltf.WriteGltfSceneToStream(&m, out, false, true)) return make_error(ErrorCode::Internal, "assembly.glb: tinygltf could not write");
  return out.str();
}

}  // namespace interlock::io
