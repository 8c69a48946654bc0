// glTF export of a material on a UV sphere (see material_gltf.h).
#include "gltf/material_gltf.h"

#include "core/atomic_file.h"
#include "geometry/primitives.h"
#include "image/rgba_reader.h"
#include "gltf/gltf_material_factors.h"
#include "gltf/gltf_value.h"
#include "material/material_parameters.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <cstring>
#include <fstream>
#include <sstream>

namespace lookbench {
namespace fs = std::filesystem;
using nlohmann::json;
using gltf_detail::toValue;

namespace {

constexpr int kArrayBuffer = 34962;        // GL_ARRAY_BUFFER
constexpr int kElementArrayBuffer = 34963; // GL_ELEMENT_ARRAY_BUFFER
constexpr int kLinearMipmapLinear = 9987, kLinear = 9729, kRepeat = 10497;

// glTF wants the image files; we copy them ourselves, so tinygltf must not re-encode anything.
bool keepImageUri(const std::string*, const std::string*, const tinygltf::Image*, bool, std::string*, void*)
{
    return false;
}

std::string copyFile(const fs::path& from, const fs::path& to)
{
    std::ifstream in(from, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    if (!in && !in.eof())
        return from.string() + ": cannot read the texture";
    return writeFileAtomically(to, s.str());
}

// A DirectX-convention normal map becomes OpenGL convention: g' = 1 - g.
std::string copyFlippingGreen(const fs::path& from, const fs::path& to)
{
    OIIO::ImageBuf in(from.string(), 0, 0, nullptr, &unassociatedAlphaConfig());
    if (!in.read(0, 0, true, OIIO::TypeDesc::FLOAT))
        return from.string() + ": cannot read the normal map: " + in.geterror();
    const int channels = in.nchannels();
    std::vector<float> scale(size_t(channels), 1.0f), offset(size_t(channels), 0.0f);
    if (channels >= 2) {
        scale[1] = -1.0f;
        offset[1] = 1.0f;
    }
    OIIO::ImageBuf out = OIIO::ImageBufAlgo::mad(in, scale, offset);
    const OIIO::TypeDesc format = in.nativespec().format;
    return replaceFileAtomically(to, [&](const fs::path& temp) -> std::string {
        return out.write(temp.string(), format) ? std::string() : out.geterror();
    });
}

template <typename T>
size_t appendBytes(std::vector<unsigned char>& buffer, const T* data, size_t count)
{
    // Every view starts 4-byte aligned, as glTF requires for float and uint32 components.
    while (buffer.size() % 4 != 0)
        buffer.push_back(0);
    const size_t offset = buffer.size();
    buffer.resize(offset + count * sizeof(T));
    std::memcpy(buffer.data() + offset, data, count * sizeof(T));
    return offset;
}

int addView(tinygltf::Model& model, size_t offset, size_t length, int target)
{
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteOffset = offset;
    view.byteLength = length;
    view.target = target;
    model.bufferViews.push_back(view);
    return int(model.bufferViews.size() - 1);
}

int addAccessor(tinygltf::Model& model, int view, int componentType, size_t count, int type)
{
    tinygltf::Accessor a;
    a.bufferView = view;
    a.componentType = componentType;
    a.count = count;
    a.type = type;
    model.accessors.push_back(a);
    return int(model.accessors.size() - 1);
}

void addSphereMesh(tinygltf::Model& model)
{
    const MeshData mesh = makeUvSphere(1.0f, 64, 32);
    std::vector<glm::vec3> positions, normals;
    std::vector<glm::vec4> tangents;
    std::vector<glm::vec2> uvs;
    for (const auto& v : mesh.vertices) {
        positions.push_back(v.position);
        normals.push_back(v.normal);
        tangents.push_back(v.tangent);
        uvs.push_back(v.uv0);
    }
    std::vector<unsigned char>& bytes = model.buffers.emplace_back().data;
    const size_t n = positions.size();
    const size_t pOff = appendBytes(bytes, positions.data(), n);
    const size_t nOff = appendBytes(bytes, normals.data(), n);
    const size_t tOff = appendBytes(bytes, tangents.data(), n);
    const size_t uOff = appendBytes(bytes, uvs.data(), n);
    const size_t iOff = appendBytes(bytes, mesh.indices.data(), mesh.indices.size());

    tinygltf::Primitive prim;
    const int position = addAccessor(model, addView(model, pOff, n * 12, kArrayBuffer), TINYGLTF_COMPONENT_TYPE_FLOAT, n,
                                     TINYGLTF_TYPE_VEC3);
    model.accessors[size_t(position)].minValues = {mesh.boundsMin.x, mesh.boundsMin.y, mesh.boundsMin.z};
    model.accessors[size_t(position)].maxValues = {mesh.boundsMax.x, mesh.boundsMax.y, mesh.boundsMax.z};
    prim.attributes["POSITION"] = position;
    prim.attributes["NORMAL"] = addAccessor(model, addView(model, nOff, n * 12, kArrayBuffer),
                                            TINYGLTF_COMPONENT_TYPE_FLOAT, n, TINYGLTF_TYPE_VEC3);
    prim.attributes["TANGENT"] = addAccessor(model, addView(model, tOff, n * 16, kArrayBuffer),
                                             TINYGLTF_COMPONENT_TYPE_FLOAT, n, TINYGLTF_TYPE_VEC4);
    prim.attributes["TEXCOORD_0"] = addAccessor(model, addView(model, uOff, n * 8, kArrayBuffer),
                                                TINYGLTF_COMPONENT_TYPE_FLOAT, n, TINYGLTF_TYPE_VEC2);
    prim.indices = addAccessor(model, addView(model, iOff, mesh.indices.size() * 4, kElementArrayBuffer),
                               TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, mesh.indices.size(), TINYGLTF_TYPE_SCALAR);
    prim.material = 0;
    prim.mode = TINYGLTF_MODE_TRIANGLES;
    tinygltf::Mesh m;
    m.name = "sphere";
    m.primitives.push_back(prim);
    model.meshes.push_back(m);
    tinygltf::Node node;
    node.mesh = 0;
    node.name = "sphere";
    model.nodes.push_back(node);
    tinygltf::Scene scene;
    scene.nodes.push_back(0);
    model.scenes.push_back(scene);
    model.defaultScene = 0;
}

// The parameters glTF has no word for, as the table's extras rows name them: our import reads them back.
json lookbenchExtras(const Material& m)
{
    json extras = json::object();
    for (const MaterialParameter& p : materialParameters()) {
        if (p.gltf.place != GltfPlace::Extras)
            continue;
        switch (p.kind) {
        case ParameterKind::Number: extras[p.key] = shortestDouble(m.*p.number); break;
        case ParameterKind::Integer: extras[p.key] = m.*p.integer; break;
        case ParameterKind::Boolean: extras[p.key] = m.*p.boolean; break;
        case ParameterKind::Colour:
        case ParameterKind::Vec2: break; // none in the extras (the table's test holds the rows to that)
        }
    }
    return extras;
}

} // namespace

std::string exportMaterialGltf(const MaterialDocument& document, const fs::path& gltfPath)
{
    const Material& m = document.material;
    for (const auto& missing : findMissingTextures(m))
        return gltfPath.string() + ": " + describeMissingTexture(missing);
    const fs::path folder = fs::absolute(gltfPath).parent_path();
    const std::string stem = gltfPath.stem().string();
    std::error_code ec;
    fs::create_directories(folder, ec);

    tinygltf::Model model;
    model.asset.version = "2.0";
    model.asset.generator = "Lookbench " LOOKBENCH_VERSION;
    addSphereMesh(model);
    model.buffers[0].uri = stem + ".bin";

    tinygltf::Sampler sampler;
    sampler.minFilter = kLinearMipmapLinear;
    sampler.magFilter = kLinear;
    sampler.wrapS = sampler.wrapT = kRepeat;
    model.samplers.push_back(sampler);

    // One image and texture per used slot, the file copied beside the .gltf.
    std::array<int, kTextureSlotCount> textureOf;
    textureOf.fill(-1);
    std::array<std::string, kTextureSlotCount> uriOf;
    for (size_t i = 0; i < kTextureSlotCount; ++i) {
        const TextureRef& t = m.textures[i];
        if (t.empty())
            continue;
        const std::string uri = stem + "_" + textureSlotName(TextureSlot(i)) + fs::path(t.path).extension().string();
        const bool flip = TextureSlot(i) == TextureSlot::Normal && m.normalConvention == NormalConvention::DirectX;
        if (std::string e = flip ? copyFlippingGreen(t.path, folder / uri) : copyFile(t.path, folder / uri); !e.empty())
            return e;
        uriOf[i] = uri;
        if (TextureSlot(i) == TextureSlot::Height)
            continue; // glTF has no height slot: referenced from extras only
        tinygltf::Image image;
        image.uri = uri;
        image.name = textureSlotName(TextureSlot(i));
        model.images.push_back(image);
        tinygltf::Texture texture;
        texture.source = int(model.images.size() - 1);
        texture.sampler = 0;
        model.textures.push_back(texture);
        textureOf[i] = int(model.textures.size() - 1);
    }

    const bool transformed = m.uvTiling != glm::vec2(1.0f) || m.uvOffset != glm::vec2(0.0f);
    tinygltf::ExtensionMap uvTransform;
    if (transformed)
        uvTransform["KHR_texture_transform"] =
            toValue(json{{"scale", {shortestDouble(m.uvTiling.x), shortestDouble(m.uvTiling.y)}},
                          {"offset", {shortestDouble(m.uvOffset.x), shortestDouble(m.uvOffset.y)}}});
    auto slotTexture = [&](TextureSlot s) { return textureOf[size_t(s)]; };

    tinygltf::Material mat;
    mat.name = m.name;
    std::vector<std::string> used;
    writeGltfFactors(m, mat, &used);
    if (int t = slotTexture(TextureSlot::BaseColor); t >= 0) {
        mat.pbrMetallicRoughness.baseColorTexture.index = t;
        mat.pbrMetallicRoughness.baseColorTexture.extensions = uvTransform;
    }
    if (int t = slotTexture(TextureSlot::Orm); t >= 0) {
        mat.pbrMetallicRoughness.metallicRoughnessTexture.index = t;
        mat.pbrMetallicRoughness.metallicRoughnessTexture.extensions = uvTransform;
        mat.occlusionTexture.index = t;
        mat.occlusionTexture.extensions = uvTransform;
    }
    if (int t = slotTexture(TextureSlot::Normal); t >= 0) {
        mat.normalTexture.index = t;
        mat.normalTexture.extensions = uvTransform;
    }
    if (int t = slotTexture(TextureSlot::Emissive); t >= 0) {
        mat.emissiveTexture.index = t;
        mat.emissiveTexture.extensions = uvTransform;
    }
    if (int t = slotTexture(TextureSlot::ClearcoatNormal); t >= 0) {
        // The coat's own normal map lives in its extension's object (KHR_materials_clearcoat).
        tinygltf::Value::Object coat;
        if (const auto it = mat.extensions.find("KHR_materials_clearcoat"); it != mat.extensions.end())
            coat = it->second.Get<tinygltf::Value::Object>();
        else
            used.push_back("KHR_materials_clearcoat");
        tinygltf::Value::Object info{{"index", tinygltf::Value(t)}};
        if (transformed)
            info["extensions"] = tinygltf::Value(tinygltf::Value::Object(uvTransform.begin(), uvTransform.end()));
        coat["clearcoatNormalTexture"] = tinygltf::Value(std::move(info));
        mat.extensions["KHR_materials_clearcoat"] = tinygltf::Value(std::move(coat));
    }
    if (transformed)
        used.push_back("KHR_texture_transform");
    model.extensionsUsed = used;

    json lookbench = lookbenchExtras(m);
    if (!uriOf[size_t(TextureSlot::Height)].empty())
        lookbench["heightTexture"] = uriOf[size_t(TextureSlot::Height)];
    mat.extras = toValue(json{{"lookbench", lookbench}});
    model.materials.push_back(mat);

    // The .bin is written by tinygltf beside the temporary .gltf under its final name.
    return replaceFileAtomically(gltfPath, [&](const fs::path& temp) -> std::string {
        tinygltf::TinyGLTF writer;
        writer.SetImageWriter(keepImageUri, nullptr);
        if (!writer.WriteGltfSceneToFile(&model, temp.string(), false, false, true, false))
            return "tinygltf could not write the file";
        return {};
    });
}

} // namespace lookbench
