#include "gltf/gltf_accessors.h"

#include <algorithm>
#include <cstring>

namespace lookbench {

namespace {

int componentSize(int componentType)
{
    switch (componentType) {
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

int typeComponents(int type)
{
    switch (type) {
    case TINYGLTF_TYPE_SCALAR:
        return 1;
    case TINYGLTF_TYPE_VEC2:
        return 2;
    case TINYGLTF_TYPE_VEC3:
        return 3;
    case TINYGLTF_TYPE_VEC4:
        return 4;
    default:
        return 0; // matrices are never vertex attributes we read
    }
}

const char* typeName(int components)
{
    static const char* names[] = {"?", "SCALAR", "VEC2", "VEC3", "VEC4"};
    return names[components >= 0 && components <= 4 ? components : 0];
}

// A contiguous byte range proven to lie inside a buffer.
struct Range {
    const unsigned char* data = nullptr;
    size_t stride = 0;
};

// Proves that `count` elements of `elementSize` bytes at `offset` with `stride` (0: packed) lie inside
// buffer view `viewIndex`, and the view inside its buffer. All sums are checked against overflow.
std::string locate(const tinygltf::Model& model, const std::string& what, int viewIndex, size_t offset,
                   size_t count, size_t elementSize, bool allowStride, Range* out)
{
    if (viewIndex < 0 || size_t(viewIndex) >= model.bufferViews.size())
        return what + " names buffer view " + std::to_string(viewIndex) + ", which does not exist";
    const tinygltf::BufferView& view = model.bufferViews[size_t(viewIndex)];
    if (view.buffer < 0 || size_t(view.buffer) >= model.buffers.size())
        return "buffer view " + std::to_string(viewIndex) + " names buffer " + std::to_string(view.buffer) +
               ", which does not exist";
    const size_t bufferSize = model.buffers[size_t(view.buffer)].data.size();
    if (view.byteOffset > bufferSize || view.byteLength > bufferSize - view.byteOffset)
        return "buffer view " + std::to_string(viewIndex) + " (bytes " + std::to_string(view.byteOffset) + " to " +
               std::to_string(view.byteOffset + view.byteLength) + ") lies outside buffer " +
               std::to_string(view.buffer) + " (" + std::to_string(bufferSize) + " bytes)";
    size_t stride = elementSize;
    if (allowStride && view.byteStride != 0) {
        if (view.byteStride < elementSize)
            return "buffer view " + std::to_string(viewIndex) + " has byteStride " + std::to_string(view.byteStride) +
                   ", smaller than the " + std::to_string(elementSize) + "-byte elements of " + what;
        stride = view.byteStride;
    }
    // needed = offset + stride * (count - 1) + elementSize, each step checked.
    const size_t limit = view.byteLength;
    bool fits = offset <= limit && elementSize <= limit - offset;
    if (fits && count > 1) {
        const size_t room = limit - offset - elementSize;
        fits = (count - 1) <= room / stride;
    }
    if (!fits) {
        // Report the size the accessor claims, saturating instead of wrapping.
        const long double needed = (long double)offset + (long double)stride * (long double)(count - 1) +
                                   (long double)elementSize;
        return what + " reads past the end of buffer view " + std::to_string(viewIndex) + " (needs " +
               (needed > 1e18L ? std::string("more than 10^18") : std::to_string((unsigned long long)needed)) +
               " bytes, the view has " + std::to_string(limit) + ")";
    }
    out->data = model.buffers[size_t(view.buffer)].data.data() + view.byteOffset + offset;
    out->stride = stride;
    return {};
}

float readComponent(const unsigned char* p, int componentType, bool normalized)
{
    switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_FLOAT: {
        float f;
        std::memcpy(&f, p, 4);
        return f;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
        return normalized ? float(*p) / 255.0f : float(*p);
    case TINYGLTF_COMPONENT_TYPE_BYTE: {
        const float c = float(static_cast<signed char>(*p));
        return normalized ? std::max(c / 127.0f, -1.0f) : c;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
        std::uint16_t v;
        std::memcpy(&v, p, 2);
        return normalized ? float(v) / 65535.0f : float(v);
    }
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
        std::int16_t v;
        std::memcpy(&v, p, 2);
        return normalized ? std::max(float(v) / 32767.0f, -1.0f) : float(v);
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
        std::uint32_t v;
        std::memcpy(&v, p, 4);
        return float(v);
    }
    default:
        return 0.0f;
    }
}

std::uint32_t readIndex(const unsigned char* p, int componentType)
{
    switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
        return *p;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
        std::uint16_t v;
        std::memcpy(&v, p, 2);
        return v;
    }
    default: {
        std::uint32_t v;
        std::memcpy(&v, p, 4);
        return v;
    }
    }
}

std::string checkHeader(const tinygltf::Model& model, int index, size_t maxCount, std::string* what)
{
    *what = "accessor " + std::to_string(index);
    if (index < 0 || size_t(index) >= model.accessors.size())
        return *what + " does not exist (the file has " + std::to_string(model.accessors.size()) + ")";
    const tinygltf::Accessor& a = model.accessors[size_t(index)];
    if (a.count == 0)
        return *what + " has no elements (count 0)";
    if (a.count > maxCount)
        return *what + " has " + std::to_string(a.count) + " elements, more than the limit of " +
               std::to_string(maxCount);
    if (componentSize(a.componentType) == 0)
        return *what + " has an invalid componentType " + std::to_string(a.componentType);
    return {};
}

// Applies a sparse substitution: `apply(elementIndex, valuePointer)` for each sparse entry.
template <typename Apply>
std::string applySparse(const tinygltf::Model& model, const tinygltf::Accessor& a, const std::string& what,
                        size_t elementSize, Apply apply)
{
    if (!a.sparse.isSparse)
        return {};
    if (a.sparse.count <= 0 || size_t(a.sparse.count) > a.count)
        return what + " has a sparse count of " + std::to_string(a.sparse.count) + " for " +
               std::to_string(a.count) + " elements";
    const int indexType = a.sparse.indices.componentType;
    const int indexSize = componentSize(indexType);
    if (indexType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE && indexType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
        indexType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
        return what + " has sparse indices of invalid componentType " + std::to_string(indexType);
    if (a.sparse.indices.byteOffset < 0 || a.sparse.values.byteOffset < 0)
        return what + " has a negative sparse byteOffset";
    Range indices, values;
    const size_t n = size_t(a.sparse.count);
    std::string err = locate(model, what + " (sparse indices)", a.sparse.indices.bufferView,
                             size_t(a.sparse.indices.byteOffset), n, size_t(indexSize), false, &indices);
    if (err.empty())
        err = locate(model, what + " (sparse values)", a.sparse.values.bufferView, size_t(a.sparse.values.byteOffset),
                     n, elementSize, false, &values);
    if (!err.empty())
        return err;
    for (size_t i = 0; i < n; ++i) {
        const std::uint32_t target = readIndex(indices.data + i * size_t(indexSize), indexType);
        if (target >= a.count)
            return what + " has sparse index " + std::to_string(target) + " out of range (count " +
                   std::to_string(a.count) + ")";
        apply(target, values.data + i * elementSize);
    }
    return {};
}

} // namespace

size_t accessorCount(const tinygltf::Model& model, int index)
{
    return index >= 0 && size_t(index) < model.accessors.size() ? model.accessors[size_t(index)].count : 0;
}

std::string readFloatAccessor(const tinygltf::Model& model, int index, int components, size_t maxCount,
                              std::vector<float>* out)
{
    std::string what;
    if (std::string err = checkHeader(model, index, maxCount, &what); !err.empty())
        return err;
    const tinygltf::Accessor& a = model.accessors[size_t(index)];
    if (typeComponents(a.type) != components)
        return what + " is not " + typeName(components);
    const size_t compSize = size_t(componentSize(a.componentType));
    const size_t elementSize = compSize * size_t(components);
    const size_t n = size_t(components);
    if (a.bufferView >= 0) {
        Range r;
        if (std::string err = locate(model, what, a.bufferView, a.byteOffset, a.count, elementSize, true, &r);
            !err.empty())
            return err;
        out->resize(a.count * n);
        float* dst = out->data();
        if (a.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT && r.stride == elementSize) {
            std::memcpy(dst, r.data, a.count * elementSize); // the common case, proven in bounds above
        } else {
            for (size_t e = 0; e < a.count; ++e)
                for (size_t c = 0; c < n; ++c)
                    dst[e * n + c] = readComponent(r.data + e * r.stride + c * compSize, a.componentType, a.normalized);
        }
    } else if (a.sparse.isSparse) {
        out->assign(a.count * n, 0.0f); // glTF: no bufferView means zeros under the sparse values
    } else {
        return what + " has neither a bufferView nor sparse data";
    }
    return applySparse(model, a, what, elementSize, [&](std::uint32_t target, const unsigned char* p) {
        for (size_t c = 0; c < n; ++c)
            (*out)[target * n + c] = readComponent(p + c * compSize, a.componentType, a.normalized);
    });
}

std::string readIndexAccessor(const tinygltf::Model& model, int index, size_t maxCount,
                              std::vector<std::uint32_t>* out)
{
    std::string what;
    if (std::string err = checkHeader(model, index, maxCount, &what); !err.empty())
        return err;
    const tinygltf::Accessor& a = model.accessors[size_t(index)];
    if (a.type != TINYGLTF_TYPE_SCALAR ||
        (a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
         a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
         a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT))
        return what + " (indices) is not a SCALAR of unsigned byte, short or int";
    const size_t elementSize = size_t(componentSize(a.componentType));
    if (a.bufferView < 0)
        return what + " (indices) has no bufferView";
    Range r;
    // Index data is tightly packed by definition (byteStride is for vertex attributes only).
    if (std::string err = locate(model, what, a.bufferView, a.byteOffset, a.count, elementSize, false, &r);
        !err.empty())
        return err;
    out->resize(a.count);
    if (a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT) {
        std::memcpy(out->data(), r.data, a.count * 4);
    } else {
        for (size_t e = 0; e < a.count; ++e)
            (*out)[e] = readIndex(r.data + e * elementSize, a.componentType);
    }
    return applySparse(model, a, what, elementSize,
                       [&](std::uint32_t target, const unsigned char* p) { (*out)[target] = readIndex(p, a.componentType); });
}

} // namespace lookbench
