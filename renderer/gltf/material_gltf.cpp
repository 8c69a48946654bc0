// glTF export of a material on a UV sphere (see material_gltf.h).
#include "gltf/material_gltf.h"

#include "core/atomic_file.h"
#include "geometry/primitives.h"
#include "gltf/gltf_lobe_textures.h"
#include "gltf/gltf_material_factors.h"
#include "gltf/gltf_value.h"
#include "gltf/material_gltf_textures.h"
#include "material/material_lobes.h"
#include "material/material_parameters.h"
#include "material/orm_packing.h"
#include "material/texture_channels.h"

#include <algorithm>
#include <cctype>
#include <cstring>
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

int addView(tinygltf::Model& model, size_t offset, size_t length, int target = 0)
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

// A file name as a glTF URI: bytes outside RFC 3986's unreserved set percent-encoded ("my gold.bin"
// is "my%20gold.bin"), so that readers, and the validator, resolve it to the file written.
std::string uriOf(const std::string& fileName)
{
    static const char* hex = "0123456789ABCDEF";
    std::string uri;
    for (unsigned char c : fileName) {
        if (std::isalnum(c) || c == '-' || c == '.' || c == '_' || c == '~') {
            uri += char(c);
        } else {
            uri += '%';
            uri += hex[c >> 4];
            uri += hex[c & 15];
        }
    }
    return uri;
}

} // namespace

namespace {

// How the textures travel: files beside a .gltf and its .bin, or images in the BIN chunk of a .glb.
enum class Container { Gltf, Glb };

std::string exportMaterial(const MaterialDocument& document, const fs::path& outPath, Container container)
{
    const Material& m = document.material;
    for (const auto& missing : findMissingTextures(m))
        return outPath.string() + ": " + describeMissingTexture(missing);
    const fs::path folder = fs::absolute(outPath).parent_path();
    const std::string stem = outPath.stem().string();
    std::error_code ec;
    fs::create_directories(folder, ec);

    tinygltf::Model model;
    model.asset.version = "2.0";
    model.asset.generator = "Lookbench " LOOKBENCH_VERSION;
    addSphereMesh(model);
    std::vector<unsigned char>& bin = model.buffers[0].data;


    // One image and texture per used slot: a file beside the .gltf, or bytes in the .glb's buffer.
    std::array<int, kTextureSlotCount> textureOf;
    textureOf.fill(-1);
    json heightImage; // where our import finds the height map: a file name (.gltf) or an image index (.glb)
    const OrmInputs orm = ormInputs(m);
    for (size_t i = 0; i < kTextureSlotCount; ++i) {
        const TextureRef& t = m.textures[i];
        const TextureSlot slot = TextureSlot(i);
        // Separate roughness / metallic / occlusion maps travel packed into the ORM image, glTF's layout.
        const bool packed = slot == TextureSlot::Orm && orm.hasSeparateMaps();
        if ((t.empty() && !packed) || isOrmChannelSlot(slot))
            continue;
        if (slot == TextureSlot::Anisotropy && !(m.anisotropy > 0.0f))
            continue; // glTF scales the map by anisotropyStrength: at 0 nothing would use it
        if ((slot == TextureSlot::Iridescence || slot == TextureSlot::IridescenceThickness) && !(m.iridescence > 0.0f))
            continue; // likewise iridescenceFactor: without a film its maps mean nothing
        // glTF normal maps are OpenGL-convention (green up); the convention applies to both of ours.
        const bool flip = (slot == TextureSlot::Normal || slot == TextureSlot::ClearcoatNormal) &&
                          m.normalConvention == NormalConvention::DirectX;
        const std::string base = stem + "_" + textureSlotName(slot);
        tinygltf::Image image;
        image.name = textureSlotName(slot);
        if (container == Container::Gltf && slot == TextureSlot::Height) {
            // Only our import reads it (glTF has no height slot): the file as it is, in any format.
            std::string bytes;
            if (std::string why = readTextureFile(t.path, bytes); !why.empty())
                return why;
            const std::string file = base + fs::path(t.path).extension().string();
            if (std::string e = writeFileAtomically(folder / file, bytes); !e.empty())
                return e;
            heightImage = uriOf(file);
            continue;
        }
        std::string error;
        auto encoded = packed ? packedOrmBytes(orm, &error) : gltfImageBytes(t.path, flip, &error);
        if (!encoded)
            return error;
        if (container == Container::Gltf) {
            const std::string file = base + encoded->extension;
            if (std::string e = writeFileAtomically(folder / file, encoded->bytes); !e.empty())
                return e;
            image.uri = uriOf(file);
        } else {
            const size_t offset = appendBytes(bin, encoded->bytes.data(), encoded->bytes.size());
            image.bufferView = addView(model, offset, encoded->bytes.size());
            image.mimeType = encoded->mimeType;
        }
        model.images.push_back(image);
        if (slot == TextureSlot::Height) {
            heightImage = int(model.images.size() - 1); // an image, but no texture: glTF has no slot for it
            continue;
        }
        if (model.samplers.empty()) { // one, when some texture uses it (the validator notes an unused one)
            tinygltf::Sampler sampler;
            sampler.minFilter = kLinearMipmapLinear;
            sampler.magFilter = kLinear;
            sampler.wrapS = sampler.wrapT = kRepeat;
            model.samplers.push_back(sampler);
        }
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
    for (const GltfExtensionTexture& e : kGltfExtensionTextures) {
        const int t = slotTexture(e.slot);
        if (t < 0)
            continue;
        // The lobes' textures live in their extension's object (KHR_materials_clearcoat, ...). The
        // anisotropy map has a texture only with a strength (above): glTF multiplies the two.
        tinygltf::Value::Object lobe;
        if (const auto it = mat.extensions.find(e.extension); it != mat.extensions.end())
            lobe = it->second.Get<tinygltf::Value::Object>();
        else
            used.push_back(e.extension);
        tinygltf::Value::Object info{{"index", tinygltf::Value(t)}};
        if (e.slot == TextureSlot::ClearcoatNormal && m.normalStrength != 1.0f) // one strength scales both normal maps
            info["scale"] = tinygltf::Value(shortestDouble(m.normalStrength));
        if (transformed)
            info["extensions"] = tinygltf::Value(tinygltf::Value::Object(uvTransform.begin(), uvTransform.end()));
        lobe[e.key] = tinygltf::Value(std::move(info));
        mat.extensions[e.extension] = tinygltf::Value(std::move(lobe));
    }
    // The extension is used only where a texture carries it (the validator warns otherwise).
    if (transformed && !model.textures.empty())
        used.push_back("KHR_texture_transform");
    // A volume is what transmitted light crosses: without transmission, or at thickness 0 (glTF
    // multiplies the map by the factor), it means nothing, and the validator warns about it.
    if (!volumeOn(m)) {
        mat.extensions.erase("KHR_materials_volume");
        used.erase(std::remove(used.begin(), used.end(), std::string("KHR_materials_volume")), used.end());
    }
    model.extensionsUsed = used;

    json lookbench = lookbenchExtras(m);
    if (heightImage.is_string())
        lookbench["heightTexture"] = heightImage;
    else if (heightImage.is_number())
        lookbench["heightImage"] = heightImage;
    mat.extras = toValue(json{{"lookbench", lookbench}});
    model.materials.push_back(mat);

    // tinygltf serialises into memory; every file is then written atomically by us.
    tinygltf::TinyGLTF writer;
    writer.SetImageWriter(keepImageUri, nullptr);
    std::ostringstream out;
    if (container == Container::Glb) {
        if (!writer.WriteGltfSceneToStream(&model, out, false, true))
            return outPath.string() + ": tinygltf could not write the file";
        return writeFileAtomically(outPath, out.str());
    }
    const std::string binName = stem + ".bin";
    const size_t binBytes = bin.size();
    if (std::string e = writeFileAtomically(folder / binName,
                                            std::string_view(reinterpret_cast<const char*>(bin.data()), bin.size()));
        !e.empty())
        return e;
    bin.clear(); // not embedded: the buffer entry names the .bin written above
    if (!writer.WriteGltfSceneToStream(&model, out, true, false))
        return outPath.string() + ": tinygltf could not write the file";
    json gltf = json::parse(out.str());
    gltf["buffers"][0] = json{{"byteLength", binBytes}, {"uri", uriOf(binName)}};
    return writeFileAtomically(outPath, gltf.dump(2) + "\n");
}

} // namespace

std::string exportMaterialGltf(const MaterialDocument& document, const fs::path& gltfPath)
{
    return exportMaterial(document, gltfPath, Container::Gltf);
}

std::string exportMaterialGlb(const MaterialDocument& document, const fs::path& glbPath)
{
    return exportMaterial(document, glbPath, Container::Glb);
}

} // namespace lookbench
