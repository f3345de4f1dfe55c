// three_mf.cpp — lib3mf 1.8's C interface (NMR_DLLInterfaces.h), with every handle
// released on every path.
#include "io/three_mf.h"

#include <Common/Platform/NMR_ExportStream_Callback.h>
#include <Model/COM/NMR_DLLInterfaces.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>

namespace interlock::io {
namespace {

/// Owns one lib3mf handle.
struct Handle {
  NMR::PLib3MFBase* p = nullptr;
  Handle() = default;
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  ~Handle() {
    if (p) NMR::lib3mf_release(p);
  }
};

std::string last_error(NMR::PLib3MFBase* on) {
  DWORD code = 0;
  LPCSTR message = nullptr;
  if (on && NMR::lib3mf_getlasterror(on, &code, &message) == LIB3MF_OK && message) return message;
  return "lib3mf error " + std::to_string(code);
}

/// lib3mf's export callbacks (NMR_ExportStream_Callback.h: 0 for success) on a string:
/// writes at the position, which seeks move (the ZIP writer goes back to fill in headers).
/// The callbacks have lib3mf's own types exactly (nfUint64 is unsigned long long, not
/// uint64_t's unsigned long): lib3mf calls them through ExportStream_*CallbackType.
struct ByteSink {
  std::string bytes;
  uint64_t at = 0;
  static NMR::nfUint32 write(NMR::nfByte* data, NMR::nfUint32 count, void* user) {
    ByteSink& s = *static_cast<ByteSink*>(user);
    if (s.at + count > s.bytes.size()) s.bytes.resize(size_t(s.at + count));
    std::memcpy(s.bytes.data() + s.at, data, count);
    s.at += count;
    return 0;
  }
  static NMR::nfUint32 seek(NMR::nfUint64 position, void* user) {
    ByteSink& s = *static_cast<ByteSink*>(user);
    if (position > s.bytes.size()) return 1;
    s.at = position;
    return 0;
  }
};

/// A UUID of the 3MF production extension's form, fixed by the index (version 4 bits).
std::string uuid_for(unsigned kind, unsigned index) {
  char b[40];
  std::snprintf(b, sizeof b, "%08x-0000-4000-8000-%012x", 0x1e7e10c0u + kind, index);
  return b;
}

/// The file read back holds what was written (three_mf_bytes' contract).
Status check_read_back(const std::string& bytes, const std::vector<ThreeMfObject>& objects) {
  auto wrong = [](const std::string& what) { return make_error(ErrorCode::Internal, "3MF: " + what); };
  auto back = read_three_mf_bytes(bytes, "parts.3mf");
  if (!back) return wrong("the file written does not read back (" + back.error().message + ")");
  if (back.value().size() != objects.size()) return wrong("the file written reads back with another number of objects");
  for (size_t i = 0; i < objects.size(); ++i) {
    const ThreeMfObject &o = objects[i], &b = back.value()[i];
    if (b.name != o.name || b.mesh.triangles != o.mesh.triangles || b.mesh.vertices.size() != o.mesh.vertices.size())
      return wrong("object '" + o.name + "' reads back with another name or other triangles");
    for (size_t k = 0; k < o.mesh.vertices.size(); ++k)
      for (int a = 0; a < 3; ++a) {
        const float written = float(o.mesh.vertices[k][a]), read = float(b.mesh.vertices[k][a]);
        if (std::memcmp(&written, &read, sizeof written) != 0) {
          char detail[160];
          std::snprintf(detail, sizeof detail, "vertex %zu of '%s' reads back as %.9g, not %.9g (not rounded with three_mf_coordinate)",
                        k, o.name.c_str(), double(read), double(written));
          return wrong(detail);
        }
      }
    for (int a = 0; a < 3; ++a)
      if (float(b.translation[a]) != float(o.translation[a]))
        return wrong("object '" + o.name + "' reads back at another place (not rounded with three_mf_translation)");
  }
  return Ok{};
}

}  // namespace

namespace {

/// lib3mf's text for a vertex coordinate f >= 0 (NMR_ModelWriterNode100_Mesh::putFloat):
/// the float32 product f * 1e6 truncated to an integer, printed with six decimals.
int64_t written_millionths(float f) {
  const volatile float scaled = f * 1000000.0f;
  return int64_t(scaled);
}

/// What lib3mf's reader (NMR_ModelReaderNode100_Vertex: strtof) makes of k / 1e6, k >= 0.
float read_millionths(int64_t k) {
  // k / 1e6 rounded to double, then to float, is strtof's result unless the double lies
  // exactly halfway between two floats (then the double rounding may differ): ask strtof.
  const double d = double(k) / 1e6;
  const float y = float(d);
  if (double(y) != d) {
    const float other = std::nextafter(y, d > double(y) ? INFINITY : -INFINITY);
    if (d == (double(y) + double(other)) / 2) {
      char text[40];
      std::snprintf(text, sizeof text, "%lld.%06lld", (long long)(k / 1000000), (long long)(k % 1000000));
      return std::strtof(text, nullptr);
    }
  }
  return y;
}

}  // namespace

float three_mf_coordinate(double v) {
  // Not every float survives: the writer truncates, so a float just below k / 1e6 comes back
  // as (k - 1) / 1e6, and above 16.7 mm the product only holds multiples of 2, 4, 8, ...
  // A value survives when the text it is written as reads back as itself; the one returned
  // is the float itself when it survives, else the surviving value of the nearest text.
  const float f = float(v);
  if (f == 0.0f || !std::isfinite(f)) return f == 0.0f ? 0.0f : f;
  const float a = std::fabs(f);
  const float sign = f < 0 ? -1.0f : 1.0f;
  const int64_t own = written_millionths(a);
  if (own > 0 && read_millionths(own) == a) return sign * a;
  const int64_t centre = std::llround(double(a) * 1e6);
  for (int64_t step = 0; step <= 64; ++step)
    for (const int64_t k : {centre - step, centre + step}) {
      if (k <= 0) continue;
      const float y = read_millionths(k);
      if (written_millionths(y) == k) return sign * y;
    }
  return f;  // none near (not seen): three_mf_bytes' read-back check then says so
}

float three_mf_translation(double t) {
  char text[40];
  std::snprintf(text, sizeof text, "%g", double(float(t)));  // std::ostream << float, precision 6
  return std::strtof(text, nullptr);
}

Result<std::string> three_mf_bytes(const std::vector<ThreeMfObject>& objects) {
  Handle model;
  auto fail = [&](const char* what, NMR::PLib3MFBase* on) {
    return make_error(ErrorCode::Internal, std::string("3MF: ") + what + ": " + last_error(on));
  };
  if (NMR::lib3mf_createmodel(reinterpret_cast<NMR::PLib3MFModel**>(&model.p)) != LIB3MF_OK)
    return make_error(ErrorCode::Internal, "3MF: lib3mf_createmodel failed");
  if (NMR::lib3mf_model_setbuilduuidutf8(model.p, uuid_for(0, 0).c_str()) != LIB3MF_OK) return fail("build UUID", model.p);
  for (size_t i = 0; i < objects.size(); ++i) {
    const ThreeMfObject& o = objects[i];
    Handle mesh;
    if (NMR::lib3mf_model_addmeshobject(model.p, reinterpret_cast<NMR::PLib3MFModelMeshObject**>(&mesh.p)) != LIB3MF_OK)
      return fail("add mesh object", model.p);
    if (NMR::lib3mf_object_setnameutf8(mesh.p, o.name.c_str()) != LIB3MF_OK ||
        NMR::lib3mf_object_setuuidutf8(mesh.p, uuid_for(1, unsigned(i)).c_str()) != LIB3MF_OK)
      return fail("name the object", mesh.p);
    // The meshes come numbered by first use (settle_rounded_mesh), so the file depends on
    // the triangles alone; the indices are checked here, not renumbered again.
    std::vector<NMR::MODELMESHVERTEX> v(o.mesh.vertices.size());
    for (size_t k = 0; k < v.size(); ++k)
      v[k] = {{float(o.mesh.vertices[k].x), float(o.mesh.vertices[k].y), float(o.mesh.vertices[k].z)}};
    std::vector<NMR::MODELMESHTRIANGLE> t(o.mesh.triangles.size());
    for (size_t k = 0; k < t.size(); ++k)
      for (int c = 0; c < 3; ++c) {
        const int32_t at = o.mesh.triangles[k][size_t(c)];
        if (at < 0 || size_t(at) >= v.size()) return make_error(ErrorCode::Internal, "3MF: a triangle index out of range");
        t[k].m_nIndices[c] = DWORD(at);
      }
    if (NMR::lib3mf_meshobject_setgeometry(mesh.p, v.data(), DWORD(v.size()), t.data(), DWORD(t.size())) != LIB3MF_OK)
      return fail("set the geometry", mesh.p);
    NMR::MODELTRANSFORM m = {{{1, 0, 0, float(o.translation.x)}, {0, 1, 0, float(o.translation.y)},
                              {0, 0, 1, float(o.translation.z)}}};
    Handle item;
    if (NMR::lib3mf_model_addbuilditem(model.p, mesh.p, &m, reinterpret_cast<NMR::PLib3MFModelBuildItem**>(&item.p)) !=
        LIB3MF_OK)
      return fail("add the build item", model.p);
    if (NMR::lib3mf_builditem_setuuidutf8(item.p, uuid_for(2, unsigned(i)).c_str()) != LIB3MF_OK)
      return fail("build item UUID", item.p);
  }
  Handle writer;
  if (NMR::lib3mf_model_querywriter(model.p, "3mf", reinterpret_cast<NMR::PLib3MFModelWriter**>(&writer.p)) != LIB3MF_OK)
    return fail("writer", model.p);
  // Written once, into a growing buffer: lib3mf_writer_getstreamsize (what writetobuffer
  // needs first) writes the whole file, deflate included, only to count its bytes.
  ByteSink sink;
  NMR::ExportStream_WriteCallbackType write = &ByteSink::write;
  NMR::ExportStream_SeekCallbackType seek = &ByteSink::seek;
  if (NMR::lib3mf_writer_writetocallback(writer.p, reinterpret_cast<void*>(write),
                                         reinterpret_cast<void*>(seek), &sink) != LIB3MF_OK)
    return fail("write", writer.p);
  std::string bytes = std::move(sink.bytes);
  if (Status st = check_read_back(bytes, objects); !st) return st.error();
  return bytes;
}

namespace {

/// Every build item of a model that a reader has filled.
Result<std::vector<ThreeMfObject>> build_items(NMR::PLib3MFBase* model, const std::string& source) {
  auto bad = [&](const std::string& what) { return make_error(ErrorCode::InvalidInput, source + ": " + what); };
  Handle items;
  if (NMR::lib3mf_model_getbuilditems(model, reinterpret_cast<NMR::PLib3MFModelBuildItemIterator**>(&items.p)) != LIB3MF_OK)
    return bad("no build items: " + last_error(model));
  std::vector<ThreeMfObject> out;
  for (;;) {
    BOOL more = false;
    if (NMR::lib3mf_builditemiterator_movenext(items.p, &more) != LIB3MF_OK || !more) break;
    Handle item, object;
    if (NMR::lib3mf_builditemiterator_getcurrent(items.p, reinterpret_cast<NMR::PLib3MFModelBuildItem**>(&item.p)) != LIB3MF_OK ||
        NMR::lib3mf_builditem_getobjectresource(item.p, reinterpret_cast<NMR::PLib3MFModelObjectResource**>(&object.p)) !=
            LIB3MF_OK)
      return bad("a build item without its object");
    BOOL is_mesh = false;
    if (NMR::lib3mf_object_ismeshobject(object.p, &is_mesh) != LIB3MF_OK || !is_mesh) return bad("a build item is no mesh");
    NMR::MODELTRANSFORM m;
    if (NMR::lib3mf_builditem_getobjecttransform(item.p, &m) != LIB3MF_OK) return bad("a build item without transform");
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c)
        if (m.m_fFields[r][c] != (r == c ? 1.0f : 0.0f)) return bad("a build item turns its object (translations only)");
    ThreeMfObject o;
    o.translation = {m.m_fFields[0][3], m.m_fFields[1][3], m.m_fFields[2][3]};
    ULONG needed = 0;
    NMR::lib3mf_object_getnameutf8(object.p, nullptr, 0, &needed);
    std::string name(size_t(needed) + 1, '\0');
    if (NMR::lib3mf_object_getnameutf8(object.p, name.data(), ULONG(name.size()), &needed) != LIB3MF_OK)
      return bad("an object without a name");
    name.resize(std::min(name.size(), size_t(needed)));
    o.name = name.c_str();
    DWORD nv = 0, nt = 0;
    NMR::lib3mf_meshobject_getvertexcount(object.p, &nv);
    NMR::lib3mf_meshobject_gettrianglecount(object.p, &nt);
    std::vector<NMR::MODELMESHVERTEX> v(nv);
    std::vector<NMR::MODELMESHTRIANGLE> t(nt);
    DWORD got = 0;
    if ((nv && NMR::lib3mf_meshobject_getvertices(object.p, v.data(), nv, &got) != LIB3MF_OK) ||
        (nt && NMR::lib3mf_meshobject_gettriangleindices(object.p, t.data(), nt, &got) != LIB3MF_OK))
      return bad("object '" + o.name + "': unreadable mesh");
    for (const auto& p : v) o.mesh.vertices.push_back({p.m_fPosition[0], p.m_fPosition[1], p.m_fPosition[2]});
    for (const auto& q : t)
      o.mesh.triangles.push_back({int32_t(q.m_nIndices[0]), int32_t(q.m_nIndices[1]), int32_t(q.m_nIndices[2])});
    out.push_back(std::move(o));
  }
  return out;
}

/// A model and its 3MF reader.
struct ReadingModel {
  Handle model, reader;
  Status open(const std::string& source) {
    if (NMR::lib3mf_createmodel(reinterpret_cast<NMR::PLib3MFModel**>(&model.p)) != LIB3MF_OK)
      return make_error(ErrorCode::Internal, "3MF: lib3mf_createmodel failed");
    if (NMR::lib3mf_model_queryreader(model.p, "3mf", reinterpret_cast<NMR::PLib3MFModelReader**>(&reader.p)) != LIB3MF_OK)
      return make_error(ErrorCode::InvalidInput, source + ": no 3MF reader: " + last_error(model.p));
    return Ok{};
  }
};

}  // namespace

Result<std::vector<ThreeMfObject>> read_three_mf(const std::string& path) {
  ReadingModel m;
  if (Status st = m.open(path); !st) return st.error();
  if (NMR::lib3mf_reader_readfromfileutf8(m.reader.p, path.c_str()) != LIB3MF_OK)
    return make_error(ErrorCode::InvalidInput, path + ": unreadable 3MF: " + last_error(m.reader.p));
  return build_items(m.model.p, path);
}

Result<std::vector<ThreeMfObject>> read_three_mf_bytes(const std::string& bytes, const std::string& source) {
  ReadingModel m;
  if (Status st = m.open(source); !st) return st.error();
  std::vector<BYTE> buffer(bytes.begin(), bytes.end());
  if (NMR::lib3mf_reader_readfrombuffer(m.reader.p, buffer.data(), ULONG64(buffer.size())) != LIB3MF_OK)
    return make_error(ErrorCode::InvalidInput, source + ": unreadable 3MF: " + last_error(m.reader.p));
  return build_items(m.model.p, source);
}

}  // namespace interlock::io
