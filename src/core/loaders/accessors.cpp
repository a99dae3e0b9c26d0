#include "core/loaders/accessors.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include <fmt/format.h>
#include <tiny_gltf.h>

#include "core/loaders/loader_util.h"

namespace unilight::loaders {

namespace {

uint64_t componentBytes(int componentType) {
  switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return 2;
    case TINYGLTF_COMPONENT_TYPE_INT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return 4;
    default: return 0;
  }
}

const char* componentTypeName(int componentType) {
  switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_BYTE: return "BYTE";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return "UNSIGNED_BYTE";
    case TINYGLTF_COMPONENT_TYPE_SHORT: return "SHORT";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return "UNSIGNED_SHORT";
    case TINYGLTF_COMPONENT_TYPE_INT: return "INT";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: return "UNSIGNED_INT";
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return "FLOAT";
    default: return "an unknown component type";
  }
}

int expectedType(AccessorUse use) {
  switch (use) {
    case AccessorUse::Position:
    case AccessorUse::Normal: return TINYGLTF_TYPE_VEC3;
    case AccessorUse::Tangent: return TINYGLTF_TYPE_VEC4;
    case AccessorUse::TexCoord: return TINYGLTF_TYPE_VEC2;
    case AccessorUse::Indices: return TINYGLTF_TYPE_SCALAR;
  }
  return 0;
}

uint32_t componentCount(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR: return 1;
    case TINYGLTF_TYPE_VEC2: return 2;
    case TINYGLTF_TYPE_VEC3: return 3;
    case TINYGLTF_TYPE_VEC4: return 4;
    default: return 0;
  }
}

const char* typeName(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR: return "SCALAR";
    case TINYGLTF_TYPE_VEC2: return "VEC2";
    case TINYGLTF_TYPE_VEC3: return "VEC3";
    case TINYGLTF_TYPE_VEC4: return "VEC4";
    case TINYGLTF_TYPE_MAT2: return "MAT2";
    case TINYGLTF_TYPE_MAT3: return "MAT3";
    case TINYGLTF_TYPE_MAT4: return "MAT4";
    default: return "an unknown type";
  }
}

bool componentTypeAllowed(AccessorUse use, int componentType, bool normalized) {
  switch (use) {
    case AccessorUse::Position:
    case AccessorUse::Normal:
    case AccessorUse::Tangent: return componentType == TINYGLTF_COMPONENT_TYPE_FLOAT;
    case AccessorUse::TexCoord:
      return componentType == TINYGLTF_COMPONENT_TYPE_FLOAT ||
             (normalized && (componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ||
                             componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT));
    case AccessorUse::Indices:
      return componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ||
             componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT ||
             componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
  }
  return false;
}

const char* allowedText(AccessorUse use) {
  switch (use) {
    case AccessorUse::Position:
    case AccessorUse::Normal:
    case AccessorUse::Tangent: return "FLOAT";
    case AccessorUse::TexCoord: return "FLOAT or normalized UNSIGNED_BYTE / UNSIGNED_SHORT";
    case AccessorUse::Indices: return "UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT";
  }
  return "";
}

// One component as a float; normalized integers map to [0, 1] or [-1, 1] as glTF specifies.
double componentValue(const uint8_t* p, int componentType, bool normalized) {
  switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_FLOAT: {
      float v;
      std::memcpy(&v, p, 4);
      return v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return normalized ? p[0] / 255.0 : p[0];
    case TINYGLTF_COMPONENT_TYPE_BYTE: {
      auto v = static_cast<int8_t>(p[0]);
      return normalized ? std::max(v / 127.0, -1.0) : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
      uint16_t v;
      std::memcpy(&v, p, 2);
      return normalized ? v / 65535.0 : v;
    }
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
      int16_t v;
      std::memcpy(&v, p, 2);
      return normalized ? std::max(v / 32767.0, -1.0) : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
      uint32_t v;
      std::memcpy(&v, p, 4);
      return v;
    }
    case TINYGLTF_COMPONENT_TYPE_INT: {
      int32_t v;
      std::memcpy(&v, p, 4);
      return v;
    }
    default: return 0.0;
  }
}

}  // namespace

struct AccessorReader::Layout {
  const uint8_t* data = nullptr;  // nullptr: no buffer view, every element is zero
  uint64_t stride = 0;
  uint64_t count = 0;
  int componentType = 0;
  uint32_t components = 0;
  bool normalized = false;
  // Sparse substitution: sparseCount (index, value) pairs, tightly packed.
  uint64_t sparseCount = 0;
  const uint8_t* sparseIndices = nullptr;
  int sparseIndexType = 0;
  const uint8_t* sparseValues = nullptr;
};

void AccessorReader::fail(int index, const std::string& context, const std::string& what) const {
  failFile(fileName_, fmt::format("accessor {} ({}): {}", index, context, what));
}

AccessorReader::Layout AccessorReader::layout(int index, AccessorUse use,
                                              const std::string& context) const {
  if (index < 0 || size_t(index) >= model_.accessors.size())
    failFile(fileName_, fmt::format("{}: accessor {} does not exist ({} accessors)", context, index,
                                    model_.accessors.size()));
  const tinygltf::Accessor& accessor = model_.accessors[size_t(index)];
  if (accessor.type != expectedType(use))
    fail(index, context, fmt::format("type {}, expected {}", typeName(accessor.type),
                                     typeName(expectedType(use))));
  if (!componentTypeAllowed(use, accessor.componentType, accessor.normalized))
    fail(index, context, fmt::format("component type {}{}, expected {}",
                                     accessor.normalized ? "normalized " : "",
                                     componentTypeName(accessor.componentType), allowedText(use)));
  Layout out;
  out.componentType = accessor.componentType;
  out.components = componentCount(accessor.type);
  out.normalized = accessor.normalized;
  out.count = accessor.count;
  if (out.count == 0) fail(index, context, "count is 0");
  if (out.count > kMaxAccessorCount)
    fail(index, context, fmt::format("count {} is more than {} elements", out.count, kMaxAccessorCount));
  const uint64_t elementBytes = out.components * componentBytes(out.componentType);

  // [offset, offset + bytes) of buffer view `viewIndex`, every bound checked without overflow.
  auto viewBytes = [&](int viewIndex, uint64_t offset, uint64_t bytes, const char* what,
                       uint64_t* strideOut) -> const uint8_t* {
    if (viewIndex < 0 || size_t(viewIndex) >= model_.bufferViews.size())
      fail(index, context, fmt::format("{} buffer view {} does not exist ({} buffer views)", what,
                                       viewIndex, model_.bufferViews.size()));
    const tinygltf::BufferView& view = model_.bufferViews[size_t(viewIndex)];
    if (view.buffer < 0 || size_t(view.buffer) >= model_.buffers.size())
      fail(index, context, fmt::format("buffer view {} refers to buffer {}, which does not exist",
                                       viewIndex, view.buffer));
    const std::vector<unsigned char>& buffer = model_.buffers[size_t(view.buffer)].data;
    if (view.byteOffset > buffer.size() || view.byteLength > buffer.size() - view.byteOffset)
      fail(index, context, fmt::format("buffer view {} (byteOffset {}, byteLength {}) runs past the "
                                       "end of buffer {} ({} bytes)", viewIndex, view.byteOffset,
                                       view.byteLength, view.buffer, buffer.size()));
    if (strideOut) {
      if (view.byteStride != 0 && view.byteStride < elementBytes)
        fail(index, context, fmt::format("buffer view {} has byteStride {}, less than the {}-byte "
                                         "element", viewIndex, view.byteStride, elementBytes));
      *strideOut = view.byteStride != 0 ? view.byteStride : elementBytes;
      // count <= 2^32 and stride <= 252 (tinygltf's limit): no overflow in 64 bits.
      bytes = (out.count - 1) * *strideOut + elementBytes;
    }
    if (offset > view.byteLength || bytes > view.byteLength - offset)
      fail(index, context, fmt::format("{} needs bytes [{}, {} + {}) of buffer view {}, which has {} "
                                       "bytes", what, offset, offset, bytes, viewIndex,
                                       view.byteLength));
    return buffer.data() + view.byteOffset + offset;
  };

  if (accessor.bufferView >= 0 || !accessor.sparse.isSparse) {
    // No buffer view is allowed only for sparse accessors (zeros, then substituted values).
    out.data = viewBytes(accessor.bufferView, accessor.byteOffset, 0, "its data", &out.stride);
  }
  if (accessor.sparse.isSparse) {
    const auto& sparse = accessor.sparse;
    if (sparse.count < 1 || uint64_t(sparse.count) > out.count)
      fail(index, context, fmt::format("sparse count {} is not in [1, {}]", sparse.count, out.count));
    out.sparseCount = uint64_t(sparse.count);
    out.sparseIndexType = sparse.indices.componentType;
    if (out.sparseIndexType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
        out.sparseIndexType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
        out.sparseIndexType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
      fail(index, context, fmt::format("sparse indices have component type {}, expected an unsigned "
                                       "integer type", componentTypeName(out.sparseIndexType)));
    if (sparse.indices.byteOffset < 0 || sparse.values.byteOffset < 0)
      fail(index, context, "sparse byteOffset is negative");
    out.sparseIndices = viewBytes(sparse.indices.bufferView, uint64_t(sparse.indices.byteOffset),
                                  out.sparseCount * componentBytes(out.sparseIndexType),
                                  "its sparse indices", nullptr);
    out.sparseValues = viewBytes(sparse.values.bufferView, uint64_t(sparse.values.byteOffset),
                                 out.sparseCount * elementBytes, "its sparse values", nullptr);
  }
  return out;
}

uint64_t AccessorReader::check(int index, AccessorUse use, const std::string& context) const {
  return layout(index, use, context).count;
}

std::vector<float> AccessorReader::readFloats(int index, AccessorUse use,
                                              const std::string& context) const {
  Layout l = layout(index, use, context);
  const uint64_t componentSize = componentBytes(l.componentType);
  std::vector<float> values(size_t(l.count * l.components), 0.0f);
  if (l.data) {
    for (uint64_t i = 0; i < l.count; ++i) {
      const uint8_t* element = l.data + i * l.stride;
      for (uint32_t c = 0; c < l.components; ++c)
        values[size_t(i * l.components + c)] =
            float(componentValue(element + c * componentSize, l.componentType, l.normalized));
    }
  }
  for (uint64_t k = 0; k < l.sparseCount; ++k) {
    auto target = uint64_t(componentValue(l.sparseIndices + k * componentBytes(l.sparseIndexType),
                                          l.sparseIndexType, false));
    if (target >= l.count)
      fail(index, context, fmt::format("sparse index {} is not below the count {}", target, l.count));
    const uint8_t* element = l.sparseValues + k * l.components * componentSize;
    for (uint32_t c = 0; c < l.components; ++c)
      values[size_t(target * l.components + c)] =
          float(componentValue(element + c * componentSize, l.componentType, l.normalized));
  }
  for (size_t i = 0; i < values.size(); ++i)
    if (!std::isfinite(values[i]))
      fail(index, context, fmt::format("element {} component {} is {}, not a finite number",
                                       i / l.components, i % l.components, values[i]));
  return values;
}

std::vector<uint32_t> AccessorReader::readIndices(int index, const std::string& context) const {
  Layout l = layout(index, AccessorUse::Indices, context);
  const uint64_t componentSize = componentBytes(l.componentType);
  std::vector<uint32_t> indices(size_t(l.count), 0u);
  if (l.data)
    for (uint64_t i = 0; i < l.count; ++i)
      indices[size_t(i)] = uint32_t(componentValue(l.data + i * l.stride, l.componentType, false));
  for (uint64_t k = 0; k < l.sparseCount; ++k) {
    auto target = uint64_t(componentValue(l.sparseIndices + k * componentBytes(l.sparseIndexType),
                                          l.sparseIndexType, false));
    if (target >= l.count)
      fail(index, context, fmt::format("sparse index {} is not below the count {}", target, l.count));
    indices[size_t(target)] =
        uint32_t(componentValue(l.sparseValues + k * componentSize, l.componentType, false));
  }
  return indices;
}

}  // namespace unilight::loaders
