// glTF material import (see material_gltf.h).
#include "gltf/material_gltf.h"

#include "core/atomic_file.h"
#include "core/input_file.h"
#include "gltf/gltf_images.h"
#include "gltf/gltf_lobe_textures.h"
#include "gltf/gltf_material_factors.h"
#include "image/rgba_reader.h"
#include "material/material_archive.h"
#include "material/material_parameters.h"
#include "gltf/gltf_value.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <fstream>

namespace lookbench {
namespace fs = std::filesystem;
using nlohmann::json;
using gltf_detail::fromValue;

namespace {

// Keeps the encoded bytes instead of decoding: we only need files, and the renderer decodes them.
bool keepEncodedBytes(tinygltf::Image* image, const int, std::string*, std::string*, int, int,
                      const unsigned char* bytes, int size, void*)
{
    image->image.assign(bytes, bytes + size);
    return true;
}

bool loadModel(const fs::path& path, tinygltf::Model& model, std::string* error)
{
    if (std::string why = checkInputFile(path, InputKind::Model); !why.empty()) {
        if (error)
            *error = path.string() + ": " + why;
        return false;
    }
    char magic[4] = {};
    std::ifstream(path, std::ios::binary).read(magic, 4);
    tinygltf::TinyGLTF loader;
    loader.SetImageLoader(keepEncodedBytes, nullptr);
    installGuardedFileReads(loader);
    std::string err, warn;
    const bool binary = std::string(magic, 4) == "glTF";
    const bool ok = binary ? loader.LoadBinaryFromFile(&model, &err, &warn, path.string())
                           : loader.LoadASCIIFromFile(&model, &err, &warn, path.string());
    if (!ok && error) {
        while (!err.empty() && err.back() == '\n')
            err.pop_back();
        *error = path.string() + ": not a readable glTF file: " + (err.empty() ? "unknown error" : err);
    }
    return ok;
}

std::string extensionForMime(const std::string& mime)
{
    if (mime == "image/jpeg")
        return ".jpg";
    if (mime == "image/webp")
        return ".webp";
    return ".png";
}

bool isDataUri(const std::string& uri)
{
    return uri.rfind("data:", 0) == 0;
}

// Percent-decoding of a glTF URI ("my%20file.png").
std::string decodeUri(const std::string& uri)
{
    std::string out;
    for (size_t i = 0; i < uri.size(); ++i) {
        if (uri[i] == '%' && i + 2 < uri.size() && std::isxdigit((unsigned char)uri[i + 1]) &&
            std::isxdigit((unsigned char)uri[i + 2])) {
            out.push_back(char(std::strtol(uri.substr(i + 1, 2).c_str(), nullptr, 16)));
            i += 2;
        } else {
            out.push_back(uri[i]);
        }
    }
    return out;
}

class Importer {
public:
    Importer(const tinygltf::Model& model, const fs::path& gltfPath, fs::path extractFolder)
        : m_model(model), m_folder(fs::absolute(gltfPath).parent_path()), m_stem(gltfPath.stem().string()),
          m_extract(std::move(extractFolder))
    {
        if (m_extract.empty())
            m_extract = m_folder / (m_stem + "_textures");
    }

    // The file of glTF texture `index`, extracting an embedded image first. "" if there is none.
    std::string textureFile(int index, const std::string& slotName, std::string* error)
    {
        if (index < 0 || size_t(index) >= m_model.textures.size())
            return {};
        return imageFile(m_model.textures[size_t(index)].source, slotName, error);
    }

    // The file of glTF image `source`, extracting it first when it is embedded. "" if there is none.
    std::string imageFile(int source, const std::string& slotName, std::string* error)
    {
        if (source < 0 || size_t(source) >= m_model.images.size())
            return {};
        const tinygltf::Image& image = m_model.images[size_t(source)];
        if (!image.uri.empty() && !isDataUri(image.uri))
            return resolveTexturePath(decodeUri(image.uri), m_folder);
        const std::string ext = isDataUri(image.uri) && image.uri.rfind("data:image/jpeg", 0) == 0
                                    ? ".jpg"
                                    : extensionForMime(image.mimeType);
        const fs::path file = m_extract / (m_stem + "_" + slotName + ext);
        std::error_code ec;
        fs::create_directories(m_extract, ec);
        const std::string bytes(image.image.begin(), image.image.end());
        if (std::string e = writeFileAtomically(file, bytes); !e.empty()) {
            *error = e;
            return {};
        }
        return file.string();
    }

    // glTF keeps occlusion (R) apart from metallic-roughness (G, B); when they are different images,
    // merge them into one ORM file. Without a metallic-roughness image G and B are white, so the
    // factors alone decide.
    std::string mergeOrm(const std::string& occlusion, const std::string& metallicRoughness, std::string* error)
    {
        OIIO::ImageBuf ao(occlusion, 0, 0, nullptr, &unassociatedAlphaConfig());
        if (!ao.read(0, 0, true, OIIO::TypeDesc::FLOAT)) {
            *error = "cannot read " + occlusion + ": " + ao.geterror();
            return {};
        }
        OIIO::ImageBuf mr;
        if (metallicRoughness.empty()) {
            mr.reset(OIIO::ImageSpec(ao.spec().width, ao.spec().height, 3, OIIO::TypeDesc::FLOAT));
            OIIO::ImageBufAlgo::fill(mr, {1.0f, 1.0f, 1.0f});
        } else {
            mr.reset(metallicRoughness, 0, 0, nullptr, &unassociatedAlphaConfig());
            if (!mr.read(0, 0, true, OIIO::TypeDesc::FLOAT)) {
                *error = "cannot read " + metallicRoughness + ": " + mr.geterror();
                return {};
            }
        }
        const OIIO::ROI roi(0, mr.spec().width, 0, mr.spec().height, 0, 1, 0, 3);
        if (ao.spec().width != mr.spec().width || ao.spec().height != mr.spec().height)
            ao = OIIO::ImageBufAlgo::resize(ao, "", 0, OIIO::ROI(0, roi.xend, 0, roi.yend, 0, 1, 0, ao.nchannels()));
        OIIO::ImageBuf orm(OIIO::ImageSpec(roi.xend, roi.yend, 3, OIIO::TypeDesc::FLOAT));
        const int mrChannels = mr.nchannels();
        for (int y = 0; y < roi.yend; ++y)
            for (int x = 0; x < roi.xend; ++x) {
                float pixel[3] = {ao.getchannel(x, y, 0, 0), mrChannels > 1 ? mr.getchannel(x, y, 0, 1) : 1.0f,
                                  mrChannels > 2 ? mr.getchannel(x, y, 0, 2) : 1.0f};
                orm.setpixel(x, y, pixel, 3);
            }
        const fs::path file = m_extract / (m_stem + "_orm.png");
        std::error_code ec;
        fs::create_directories(m_extract, ec);
        const std::string e = replaceFileAtomically(file, [&](const fs::path& temp) -> std::string {
            return orm.write(temp.string(), OIIO::TypeDesc::UINT8) ? std::string() : orm.geterror();
        });
        if (!e.empty()) {
            *error = e;
            return {};
        }
        return file.string();
    }

    std::string folderFile(const std::string& uri) const { return resolveTexturePath(decodeUri(uri), m_folder); }

private:
    const tinygltf::Model& m_model;
    fs::path m_folder;
    std::string m_stem;
    fs::path m_extract;
};

// A finite number as a double (any JSON number converts to float or int only after its clamp).
double number(const json& o, const char* key, double fallback)
{
    if (!o.is_object() || !o.contains(key) || !o[key].is_number())
        return fallback;
    const double v = o[key].get<double>();
    return std::isfinite(v) ? v : fallback;
}

// The table's extras rows from our own export's extras.lookbench. Numbers and integers are clamped to
// their range; the step counts keep max >= min, as a material must.
void readLookbenchExtras(const json& lb, Material& m)
{
    for (const MaterialParameter& p : materialParameters()) {
        if (p.gltf.place != GltfPlace::Extras)
            continue;
        switch (p.kind) {
        case ParameterKind::Number:
            m.*p.number = float(std::clamp(number(lb, p.key, m.*p.number), p.min, p.max));
            break;
        case ParameterKind::Integer:
            m.*p.integer = int(std::lround(std::clamp(number(lb, p.key, m.*p.integer), p.min, p.max)));
            break;
        case ParameterKind::Boolean:
            if (lb.contains(p.key) && lb[p.key].is_boolean())
                m.*p.boolean = lb[p.key].get<bool>();
            break;
        case ParameterKind::Colour:
        case ParameterKind::Vec2: break; // none in the extras (the table's test holds the rows to that)
        }
    }
    m.parallaxMaxSteps = std::max(m.parallaxMinSteps, m.parallaxMaxSteps);
}

json extension(const tinygltf::ExtensionMap& map, const char* name)
{
    const auto it = map.find(name);
    return it == map.end() ? json::object() : fromValue(it->second);
}

} // namespace

std::optional<std::vector<std::string>> gltfMaterialNames(const fs::path& path, std::string* error)
{
    tinygltf::Model model;
    if (!loadModel(path, model, error))
        return std::nullopt;
    std::vector<std::string> names;
    for (const auto& m : model.materials)
        names.push_back(m.name);
    return names;
}

namespace {
std::optional<MaterialDocument> importMaterial(const fs::path& path, int materialIndex, std::string* error,
                                               const fs::path& extractFolder)
{
    tinygltf::Model model;
    if (!loadModel(path, model, error))
        return std::nullopt;
    if (materialIndex < 0 || size_t(materialIndex) >= model.materials.size()) {
        if (error)
            *error = path.string() + ": materials[" + std::to_string(materialIndex) + "]: no such material (the file has " +
                     std::to_string(model.materials.size()) + ")";
        return std::nullopt;
    }
    const tinygltf::Material& g = model.materials[size_t(materialIndex)];
    Importer importer(model, path, extractFolder);
    std::string failure;
    MaterialDocument doc;
    Material& m = doc.material;
    m.name = g.name.empty() ? path.stem().string() + " " + std::to_string(materialIndex) : g.name;
    const auto& pbr = g.pbrMetallicRoughness;
    mapGltfFactors(g, "materials[" + std::to_string(materialIndex) + "]", m, nullptr); // the model loader's mapping

    m.texture(TextureSlot::BaseColor).path = importer.textureFile(pbr.baseColorTexture.index, "baseColor", &failure);
    m.texture(TextureSlot::Emissive).path = importer.textureFile(g.emissiveTexture.index, "emissive", &failure);
    m.texture(TextureSlot::Normal).path = importer.textureFile(g.normalTexture.index, "normal", &failure);

    // The lobes' textures, each a textureInfo in its extension's object (the volume's thickness and the
    // anisotropy's direction map included).
    for (const GltfExtensionTexture& e : kGltfExtensionTextures)
        if (const json lobe = extension(g.extensions, e.extension);
            lobe.contains(e.key) && lobe[e.key].is_object() && lobe[e.key].value("index", json()).is_number_integer())
            m.texture(e.slot).path =
                importer.textureFile(lobe[e.key]["index"].get<int>(), textureSlotName(e.slot), &failure);
    // One normal strength scales both normal maps: the coat's scale counts only without a base normal map.
    if (const json coat = extension(g.extensions, "KHR_materials_clearcoat");
        g.normalTexture.index < 0 && coat.contains("clearcoatNormalTexture") && coat["clearcoatNormalTexture"].is_object()) {
        const json scale = coat["clearcoatNormalTexture"].value("scale", json());
        if (scale.is_number() && std::isfinite(scale.get<double>()))
            m.normalStrength = float(std::clamp(scale.get<double>(), 0.0, 8.0));
    }

    // ORM: glTF's occlusion (R) and metallicRoughness (G, B) images may be one file or two.
    const std::string mr = importer.textureFile(pbr.metallicRoughnessTexture.index, "orm", &failure);
    const bool sameImage = g.occlusionTexture.index >= 0 && g.occlusionTexture.index == pbr.metallicRoughnessTexture.index;
    const std::string ao = sameImage ? mr : importer.textureFile(g.occlusionTexture.index, "occlusion", &failure);
    if (!ao.empty() && ao != mr)
        m.texture(TextureSlot::Orm).path = importer.mergeOrm(ao, mr, &failure);
    else if (!mr.empty())
        m.texture(TextureSlot::Orm).path = mr;
    if (ao.empty() && !mr.empty())
        m.aoStrength = 0.0f; // without an occlusion map glTF's R channel is arbitrary: AO off

    // One tiling and offset for every slot (our export writes the same on each): from the base colour
    // texture, or else the first other texture that carries KHR_texture_transform.
    std::vector<json> transforms;
    for (const tinygltf::ExtensionMap* e : {&pbr.baseColorTexture.extensions, &pbr.metallicRoughnessTexture.extensions,
                                            &g.normalTexture.extensions, &g.occlusionTexture.extensions,
                                            &g.emissiveTexture.extensions})
        transforms.push_back(extension(*e, "KHR_texture_transform"));
    for (const GltfExtensionTexture& e : kGltfExtensionTextures)
        if (const json lobe = extension(g.extensions, e.extension); lobe.contains(e.key) && lobe[e.key].is_object())
            transforms.push_back(lobe[e.key].value("extensions", json::object()).value("KHR_texture_transform", json()));
    for (const json& it : transforms)
        if (it.is_object() && it.contains("scale")) {
            m.uvTiling = glm::vec2(it["scale"][0].get<float>(), it["scale"][1].get<float>());
            if (it.contains("offset"))
                m.uvOffset = glm::vec2(it["offset"][0].get<float>(), it["offset"][1].get<float>());
            break;
        }
    // Our own export's extras: what glTF has no slot for.
    const json extras = fromValue(g.extras);
    if (extras.is_object() && extras.contains("lookbench") && extras["lookbench"].is_object()) {
        const json& lb = extras["lookbench"];
        readLookbenchExtras(lb, m);
        if (lb.contains("heightTexture") && lb["heightTexture"].is_string())
            m.texture(TextureSlot::Height).path = importer.folderFile(lb["heightTexture"].get<std::string>());
        else if (lb.contains("heightImage") && lb["heightImage"].is_number_integer())
            m.texture(TextureSlot::Height).path = importer.imageFile(lb["heightImage"].get<int>(), "height", &failure);
    }
    if (!failure.empty()) {
        if (error)
            *error = path.string() + ": " + failure;
        return std::nullopt;
    }
    doc.missingTextures = findMissingTextures(m);
    return doc;
}

} // namespace

std::optional<MaterialDocument> importGltfMaterial(const fs::path& path, int materialIndex, std::string* error,
                                                   const fs::path& extractFolder)
{
    // Extension values of the wrong type (a string where glTF wants a number array) throw from
    // nlohmann's accessors; they are a bad file, not a crash.
    try {
        return importMaterial(path, materialIndex, error, extractFolder);
    } catch (const std::exception& e) {
        if (error)
            *error = path.string() + ": malformed material extension or extras: " + e.what();
        return std::nullopt;
    }
}

std::string importGltfMaterialAsPreset(const fs::path& gltfPath, int materialIndex, const fs::path& presetFolder)
{
    // Embedded images are extracted to a scratch folder, copied into textures/, then dropped.
    const fs::path scratch = presetFolder / ".gltf-import";
    std::string error;
    auto doc = importGltfMaterial(gltfPath, materialIndex, &error, scratch);
    if (doc)
        error = exportMaterialFolder(*doc, presetFolder);
    std::error_code ec;
    fs::remove_all(scratch, ec);
    return error;
}

} // namespace lookbench
