#include "gltf_accessors.h"

#include <algorithm>
#include <cstring>

namespace posable::scene::detail {
namespace {

// An accessor without a bufferView is all zeros (plus sparse values); its count is bounded by
// this, since no buffer bounds it.
constexpr std::uint64_t max_unbacked_count = std::uint64_t{1} << 24;

int component_size(int type) {
  switch (type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
      return 2;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT:
      return 4;
    default:
      return 0;
  }
}

double component_value(const std::uint8_t* p, int type, bool normalized) {
  switch (type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE: {
      std::int8_t v;
      std::memcpy(&v, p, 1);
      return normalized ? std::max(v / 127.0, -1.0) : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return normalized ? *p / 255.0 : *p;
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
      std::int16_t v;
      std::memcpy(&v, p, 2);
      return normalized ? std::max(v / 32767.0, -1.0) : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
      std::uint16_t v;
      std::memcpy(&v, p, 2);
      return normalized ? v / 65535.0 : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
      std::uint32_t v;
      std::memcpy(&v, p, 4);
      return v;
    }
    default: {
      float v;
      std::memcpy(&v, p, 4);
      return v;
    }
  }
}

// Checks that [offset, offset + size) lies in a buffer view, and the view in its buffer; returns
// the view's first byte.
std::string view_range(const tinygltf::Model& m, int view_index, std::uint64_t offset,
                       std::uint64_t size, const std::uint8_t*& begin, std::uint64_t& view_length,
                       std::uint64_t& view_stride) {
  if (view_index < 0 || static_cast<std::size_t>(view_index) >= m.bufferViews.size()) {
    return "refers to bufferView " + std::to_string(view_index) + ", which does not exist";
  }
  const tinygltf::BufferView& view = m.bufferViews[static_cast<std::size_t>(view_index)];
  if (view.buffer < 0 || static_cast<std::size_t>(view.buffer) >= m.buffers.size()) {
    return "uses bufferView " + std::to_string(view_index) + " of a buffer that does not exist";
  }
  const std::vector<unsigned char>& data = m.buffers[static_cast<std::size_t>(view.buffer)].data;
  const std::uint64_t vo = view.byteOffset;
  const std::uint64_t vl = view.byteLength;
  if (vo > data.size() || vl > data.size() - vo) {
    return "uses bufferView " + std::to_string(view_index) + ", which claims " +
           std::to_string(vl) + " bytes at " + std::to_string(vo) + " of a buffer of " +
           std::to_string(data.size());
  }
  if (offset > vl || size > vl - offset) {
    return "claims more data than bufferView " + std::to_string(view_index) + " holds (" +
           std::to_string(offset) + " + " + std::to_string(size) + " > " + std::to_string(vl) +
           " bytes)";
  }
  begin = data.data() + vo;
  view_length = vl;
  view_stride = view.byteStride;
  return {};
}

}  // namespace

std::string check_accessor(const tinygltf::Model& m, int index, AccessorView& out) {
  if (index < 0 || static_cast<std::size_t>(index) >= m.accessors.size()) {
    return "accessor " + std::to_string(index) + " does not exist";
  }
  const tinygltf::Accessor& a = m.accessors[static_cast<std::size_t>(index)];
  const std::string label = "accessor " + std::to_string(index);
  const int csize = component_size(a.componentType);
  const int comps = tinygltf::GetNumComponentsInType(static_cast<std::uint32_t>(a.type));
  // Vectors and scalars, and the one matrix a reader needs: a skin's inverse bind matrices, float
  // MAT4 as the specification requires (no column padding at that component size).
  const bool bind_matrices =
      a.type == TINYGLTF_TYPE_MAT4 && a.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT;
  if (csize == 0 || comps <= 0 || (comps > 4 && !bind_matrices)) {
    return label + " has an unsupported component type or element type";
  }
  out.components = comps;
  out.component_type = a.componentType;
  out.normalized = a.normalized;
  out.count = a.count;
  const std::uint64_t element =
      static_cast<std::uint64_t>(csize) * static_cast<std::uint64_t>(comps);
  if (a.bufferView >= 0) {
    const std::uint8_t* begin = nullptr;
    std::uint64_t length = 0;
    std::uint64_t stride = 0;
    std::string problem = view_range(m, a.bufferView, a.byteOffset, 0, begin, length, stride);
    if (!problem.empty()) return label + " " + problem;
    if (stride == 0) stride = element;
    if (stride < element) return label + " has a byteStride smaller than its element";
    if (a.count > 0) {
      const std::uint64_t room = length - a.byteOffset;
      if (room < element || (a.count - 1) > (room - element) / stride) {
        return label + " claims " + std::to_string(a.count) +
               " elements, more than its bufferView holds (" + std::to_string(length) + " bytes)";
      }
    }
    out.base = begin + a.byteOffset;
    out.stride = static_cast<std::size_t>(stride);
  } else if (a.count > max_unbacked_count) {
    return label + " claims " + std::to_string(a.count) + " elements with no data behind them";
  }
  if (a.sparse.isSparse) {
    if (a.sparse.count < 0 || static_cast<std::uint64_t>(a.sparse.count) > a.count) {
      return label + " has a sparse count larger than its count";
    }
    if (a.sparse.indices.byteOffset < 0 || a.sparse.values.byteOffset < 0) {
      return label + " has a negative sparse byteOffset";
    }
    const int isize = component_size(a.sparse.indices.componentType);
    if (isize == 0 || a.sparse.indices.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT ||
        a.sparse.indices.componentType == TINYGLTF_COMPONENT_TYPE_BYTE ||
        a.sparse.indices.componentType == TINYGLTF_COMPONENT_TYPE_SHORT) {
      return label + " has sparse indices of an invalid type";
    }
    const std::uint8_t* begin = nullptr;
    std::uint64_t length = 0;
    std::uint64_t stride = 0;
    const auto n = static_cast<std::uint64_t>(a.sparse.count);
    std::string problem = view_range(m, a.sparse.indices.bufferView,
                                     static_cast<std::uint64_t>(a.sparse.indices.byteOffset),
                                     n * static_cast<std::uint64_t>(isize), begin, length, stride);
    if (problem.empty()) {
      problem = view_range(m, a.sparse.values.bufferView,
                           static_cast<std::uint64_t>(a.sparse.values.byteOffset), n * element,
                           begin, length, stride);
    }
    if (!problem.empty()) return label + " (sparse) " + problem;
  }
  return {};
}

std::string read_accessor(const tinygltf::Model& m, int index, std::vector<double>& values,
                          int& components) {
  AccessorView v;
  std::string problem = check_accessor(m, index, v);
  if (!problem.empty()) return problem;
  components = v.components;
  const int csize = component_size(v.component_type);
  values.assign(v.count * static_cast<std::size_t>(v.components), 0.0);
  if (v.base) {
    for (std::size_t e = 0; e < v.count; ++e) {
      const std::uint8_t* p = v.base + e * v.stride;
      for (int c = 0; c < v.components; ++c) {
        values[e * static_cast<std::size_t>(v.components) + static_cast<std::size_t>(c)] =
            component_value(p + c * csize, v.component_type, v.normalized);
      }
    }
  }
  const tinygltf::Accessor& a = m.accessors[static_cast<std::size_t>(index)];
  if (a.sparse.isSparse && a.sparse.count > 0) {
    const auto& iv = m.bufferViews[static_cast<std::size_t>(a.sparse.indices.bufferView)];
    const auto& vv = m.bufferViews[static_cast<std::size_t>(a.sparse.values.bufferView)];
    const std::uint8_t* ip = m.buffers[static_cast<std::size_t>(iv.buffer)].data.data() +
                             iv.byteOffset + static_cast<std::size_t>(a.sparse.indices.byteOffset);
    const std::uint8_t* vp = m.buffers[static_cast<std::size_t>(vv.buffer)].data.data() +
                             vv.byteOffset + static_cast<std::size_t>(a.sparse.values.byteOffset);
    const int isize = component_size(a.sparse.indices.componentType);
    for (std::size_t s = 0; s < static_cast<std::size_t>(a.sparse.count); ++s) {
      const auto target = static_cast<std::size_t>(component_value(
          ip + s * static_cast<std::size_t>(isize), a.sparse.indices.componentType, false));
      if (target >= v.count) {
        return "accessor " + std::to_string(index) + " has a sparse index out of range";
      }
      for (int c = 0; c < v.components; ++c) {
        values[target * static_cast<std::size_t>(v.components) + static_cast<std::size_t>(c)] =
            component_value(
                vp + (s * static_cast<std::size_t>(v.components) + static_cast<std::size_t>(c)) *
                         static_cast<std::size_t>(csize),
                v.component_type, v.normalized);
      }
    }
  }
  return {};
}

}  // namespace posable::scene::detail
