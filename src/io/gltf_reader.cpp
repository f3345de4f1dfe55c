// gltf_reader.cpp — glTF / GLB through tinygltf: every mesh node of the scene, node
// transforms applied, all triangle primitives (lists, strips, fans). Every accessor is
// bounds-checked here, because tinygltf does not check that views fit their buffers.
#include <tiny_gltf.h>

#include <array>
#include <cstring>

#include "io/read_mesh_file.h"

namespace interlock::io {
namespace {

using Mat4 = std::array<double, 16>;  // column-major, as glTF stores it

Mat4 identity() { return {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}; }

Mat4 multiply(const Mat4& a, const Mat4& b) {
  Mat4 r{};
  for (int c = 0; c < 4; ++c)
    for (int row = 0; row < 4; ++row) {
      double s = 0;
      for (int k = 0; k < 4; ++k) s += a[k * 4 + row] * b[c * 4 + k];
      r[c * 4 + row] = s;
    }
  return r;
}

Mat4 node_matrix(const tinygltf::Node& node) {
  if (node.matrix.size() == 16) {
    Mat4 m;
    for (int i = 0; i < 16; ++i) m[i] = node.matrix[i];
    return m;
  }
  Mat4 t = identity(), r = identity(), s = identity();
  if (node.translation.size() == 3) {
    t[12] = node.translation[0];
    t[13] = node.translation[1];
    t[14] = node.translation[2];
  }
  if (node.rotation.size() == 4) {
    double x = node.rotation[0], y = node.rotation[1], z = node.rotation[2], w = node.rotation[3];
    r = {1 - 2 * (y * y + z * z), 2 * (x * y + z * w),     2 * (x * z - y * w),     0,
         2 * (x * y - z * w),     1 - 2 * (x * x + z * z), 2 * (y * z + x * w),     0,
         2 * (x * z + y * w),     2 * (y * z - x * w),     1 - 2 * (x * x + y * y), 0,
         0,                       0,                       0,                       1};
  }
  if (node.scale.size() == 3) {
    s[0] = node.scale[0];
    s[5] = node.scale[1];
    s[10] = node.scale[2];
  }
  return multiply(t, multiply(r, s));
}

double determinant3(const Mat4& m) {
  return m[0] * (m[5] * m[10] - m[9] * m[6]) - m[4] * (m[1] * m[10] - m[9] * m[2]) +
         m[8] * (m[1] * m[6] - m[5] * m[2]);
}

/// A bounds-checked view of an accessor's elements.
struct AccessorView {
  const unsigned char* data = nullptr;
  size_t count = 0;
  size_t stride = 0;
  int component_type = 0;
};

bool view_accessor(const tinygltf::Model& model, int index, int expected_type,
                   AccessorView& view, std::string& why) {
  if (index < 0 || static_cast<size_t>(index) >= model.accessors.size()) {
    why = "accessor " + std::to_string(index) + " does not exist";
    return false;
  }
  const tinygltf::Accessor& acc = model.accessors[static_cast<size_t>(index)];
  if (acc.sparse.isSparse) {
    why = "sparse accessors are not supported";
    return false;
  }
  if (acc.type != expected_type) {
    why = "accessor " + std::to_string(index) + " has an unexpected element type";
    return false;
  }
  if (acc.bufferView < 0 || static_cast<size_t>(acc.bufferView) >= model.bufferViews.size()) {
    why = "accessor " + std::to_string(index) + " has no buffer view";
    return false;
  }
  const tinygltf::BufferView& bv = model.bufferViews[static_cast<size_t>(acc.bufferView)];
  if (bv.buffer < 0 || static_cast<size_t>(bv.buffer) >= model.buffers.size()) {
    why = "buffer view " + std::to_string(acc.bufferView) + " has no buffer";
    return false;
  }
  const std::vector<unsigned char>& buffer = model.buffers[static_cast<size_t>(bv.buffer)].data;
  int component = tinygltf::GetComponentSizeInBytes(static_cast<uint32_t>(acc.componentType));
  int ncomp = tinygltf::GetNumComponentsInType(static_cast<uint32_t>(acc.type));
  if (component <= 0 || ncomp <= 0) {
    why = "accessor " + std::to_string(index) + " has an invalid component type";
    return false;
  }
  size_t element = static_cast<size_t>(component) * static_cast<size_t>(ncomp);
  size_t stride = bv.byteStride ? bv.byteStride : element;
  if (stride < element) {
    why = "buffer view " + std::to_string(acc.bufferView) + " has a stride shorter than its element";
    return false;
  }
  // Everything the accessor touches must lie inside the view, and the view inside the buffer.
  if (bv.byteOffset > buffer.size() || bv.byteLength > buffer.size() - bv.byteOffset) {
    why = "buffer view " + std::to_string(acc.bufferView) + " runs past its buffer";
    return false;
  }
  if (acc.count > 0) {
    size_t last = (acc.count - 1);
    if (acc.byteOffset > bv.byteLength || last > (bv.byteLength - acc.byteOffset) / stride ||
        last * stride + element > bv.byteLength - acc.byteOffset) {
      why = "accessor " + std::to_string(index) + " runs past its buffer view";
      return false;
    }
  }
  view.data = buffer.data() + bv.byteOffset + acc.byteOffset;
  view.count = acc.count;
  view.stride = stride;
  view.component_type = acc.componentType;
  return true;
}

int64_t read_index(const AccessorView& v, size_t i) {
  const unsigned char* p = v.data + i * v.stride;
  switch (v.component_type) {
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return *p;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
      uint16_t x;
      std::memcpy(&x, p, 2);
      return x;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
      uint32_t x;
      std::memcpy(&x, p, 4);
      return x;
    }
    default: return -1;
  }
}

struct Walker {
  const tinygltf::Model& model;
  RawMesh& out;
  std::string error;
  int depth_limit = 64;

  bool add_primitive(const tinygltf::Primitive& prim, const Mat4& m) {
    int mode = prim.mode < 0 ? TINYGLTF_MODE_TRIANGLES : prim.mode;
    if (mode != TINYGLTF_MODE_TRIANGLES && mode != TINYGLTF_MODE_TRIANGLE_STRIP &&
        mode != TINYGLTF_MODE_TRIANGLE_FAN)
      return true;  // points and lines bound no volume
    auto pos = prim.attributes.find("POSITION");
    if (pos == prim.attributes.end()) return true;
    AccessorView pv;
    if (!view_accessor(model, pos->second, TINYGLTF_TYPE_VEC3, pv, error)) return false;
    if (pv.component_type != TINYGLTF_COMPONENT_TYPE_FLOAT) {
      error = "POSITION accessor is not float (quantized meshes are not supported)";
      return false;
    }
    const int64_t base = static_cast<int64_t>(out.vertices.size());
    for (size_t i = 0; i < pv.count; ++i) {
      float p[3];
      std::memcpy(p, pv.data + i * pv.stride, sizeof p);
      out.vertices.push_back({m[0] * p[0] + m[4] * p[1] + m[8] * p[2] + m[12],
                              m[1] * p[0] + m[5] * p[1] + m[9] * p[2] + m[13],
                              m[2] * p[0] + m[6] * p[1] + m[10] * p[2] + m[14]});
    }
    std::vector<int64_t> idx;
    if (prim.indices >= 0) {
      AccessorView iv;
      if (!view_accessor(model, prim.indices, TINYGLTF_TYPE_SCALAR, iv, error)) return false;
      idx.reserve(iv.count);
      for (size_t i = 0; i < iv.count; ++i) {
        int64_t k = read_index(iv, i);
        if (k < 0) {
          error = "index accessor has a component type other than u8/u16/u32";
          return false;
        }
        // Out-of-range stays out of range: validation counts it.
        idx.push_back(k < static_cast<int64_t>(pv.count) ? base + k : -1 - k);
      }
    } else {
      for (size_t i = 0; i < pv.count; ++i) idx.push_back(base + static_cast<int64_t>(i));
    }
    const bool flip = determinant3(m) < 0;  // a mirroring transform reverses the winding
    auto emit = [&](int64_t a, int64_t b, int64_t c) {
      if (flip) std::swap(b, c);
      out.triangles.push_back({a, b, c});
    };
    if (mode == TINYGLTF_MODE_TRIANGLES) {
      for (size_t i = 0; i + 2 < idx.size(); i += 3) emit(idx[i], idx[i + 1], idx[i + 2]);
      if (idx.size() % 3 != 0) ++out.short_polygons;
    } else if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
      for (size_t i = 0; i + 2 < idx.size(); ++i) {
        if (i % 2 == 0) emit(idx[i], idx[i + 1], idx[i + 2]);
        else emit(idx[i + 1], idx[i], idx[i + 2]);
      }
    } else {
      for (size_t i = 1; i + 1 < idx.size(); ++i) emit(idx[0], idx[i], idx[i + 1]);
    }
    return true;
  }

  bool visit(int node_index, const Mat4& parent, int depth) {
    if (node_index < 0 || static_cast<size_t>(node_index) >= model.nodes.size()) {
      error = "node " + std::to_string(node_index) + " does not exist";
      return false;
    }
    if (depth > depth_limit) {
      error = "node hierarchy deeper than " + std::to_string(depth_limit) + " (a cycle?)";
      return false;
    }
    const tinygltf::Node& node = model.nodes[static_cast<size_t>(node_index)];
    Mat4 m = multiply(parent, node_matrix(node));
    if (node.mesh >= 0) {
      if (static_cast<size_t>(node.mesh) >= model.meshes.size()) {
        error = "node " + std::to_string(node_index) + " names a missing mesh";
        return false;
      }
      for (const auto& prim : model.meshes[static_cast<size_t>(node.mesh)].primitives)
        if (!add_primitive(prim, m)) return false;
    }
    for (int child : node.children)
      if (!visit(child, m, depth + 1)) return false;
    return true;
  }
};

// Geometry needs no pixels: skip decoding embedded textures.
bool skip_image(tinygltf::Image*, const int, std::string*, std::string*, int, int,
                const unsigned char*, int, void*) {
  return true;
}

}  // namespace

Result<ReadMesh> read_with_tinygltf(const std::string& path, const std::string& display_name,
                                    MeshFormat format) {
  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(skip_image, nullptr);
  tinygltf::Model model;
  std::string err, warn;
  bool ok = false;
  try {
    ok = format == MeshFormat::Glb ? loader.LoadBinaryFromFile(&model, &err, &warn, path)
                                   : loader.LoadASCIIFromFile(&model, &err, &warn, path);
  } catch (const std::exception& e) {
    err = e.what();
    ok = false;
  }
  if (!ok) {
    auto nl = err.find('\n');
    if (nl != std::string::npos) err.resize(nl);
    return make_error(ErrorCode::InvalidInput, display_name + ": unreadable " +
                                                   format_name(format) + ": " +
                                                   (err.empty() ? "parse error" : err));
  }
  ReadMesh out;
  out.format = format;
  out.weld_by_position = true;  // exporters split vertices at normal/UV seams
  Walker walker{model, out.mesh, {}};
  std::vector<int> roots;
  if (!model.scenes.empty()) {
    size_t scene = model.defaultScene >= 0 ? static_cast<size_t>(model.defaultScene) : 0;
    if (scene >= model.scenes.size())
      return make_error(ErrorCode::InvalidInput, display_name + ": default scene does not exist");
    roots = model.scenes[scene].nodes;
  } else {
    // No scene: every node that is nobody's child is a root.
    std::vector<bool> is_child(model.nodes.size(), false);
    for (const auto& n : model.nodes)
      for (int c : n.children)
        if (c >= 0 && static_cast<size_t>(c) < is_child.size()) is_child[static_cast<size_t>(c)] = true;
    for (size_t i = 0; i < model.nodes.size(); ++i)
      if (!is_child[i]) roots.push_back(static_cast<int>(i));
  }
  for (int r : roots)
    if (!walker.visit(r, identity(), 0))
      return make_error(ErrorCode::InvalidInput,
                        display_name + ": invalid " + format_name(format) + ": " + walker.error);
  if (out.mesh.triangles.empty())
    return make_error(ErrorCode::InvalidInput, display_name + ": no triangles: the " +
                                                   format_name(format) +
                                                   " scene has no triangle primitives");
  if (!warn.empty()) out.warnings.push_back("glTF: " + warn.substr(0, warn.find('\n')));
  return out;
}

}  // namespace interlock::io
