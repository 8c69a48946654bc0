#pragma once
// glTF materials, textures, samplers and images -> ModelMaterial / ModelTexture / ModelImage.
// Built on demand: only materials that a loaded primitive uses, and only the images those materials
// name, are mapped and decoded.

#include "gltf/gltf_images.h"
#include "gltf/model_data.h"
#include "gltf/tinygltf_include.h"

#include <map>
#include <unordered_set>
#include <memory>
#include <string>
#include <vector>

namespace lookbench {

// Extensions whose meaning the loader implements (everything else is reported).
bool isSupportedGltfExtension(const std::string& name);

// KHR_texture_transform of a textureInfo's extensions as a uv matrix: uv' = T * R * S * uv, with
// R = [cos sin; -sin cos] as the extension writes it (rows). *texCoord is replaced when the extension
// overrides it.
glm::mat3 textureTransform(const tinygltf::ExtensionMap& extensions, int* texCoord);

class GltfMaterialMapper {
public:
    GltfMaterialMapper(const tinygltf::Model& model, const EncodedImages& images, int maxTextureSize,
                       ModelData* out);

    // Index into out->materials for glTF material `gltfIndex` (mapped on first use); -1 for -1 or an
    // invalid index (a warning says so once).
    int material(int gltfIndex);
    // True when the glTF material has a usable normal texture; *texCoord gets its UV set.
    bool hasNormalMap(int gltfIndex, int* texCoord) const;

private:
    int texture(int gltfTexture, bool srgb, const std::string& use);
    std::shared_ptr<const ModelImage> image(int gltfImage, const std::string& use);
    ModelTextureBinding binding(int index, int texCoord, const tinygltf::ExtensionMap& ext, bool srgb,
                                const std::string& use);
    void mapOrm(const tinygltf::Material& m, const std::string& what, ModelMaterial* out);
    // A textureInfo inside a material extension (KHR_materials_clearcoat's clearcoatTexture, ...).
    ModelTextureBinding extensionBinding(const tinygltf::Material& m, const char* extension, const char* key,
                                         bool srgb, const std::string& use);
    void mapLobeTextures(const tinygltf::Material& m, const std::string& what, ModelMaterial* out);
    void warn(const std::string& line);

    const tinygltf::Model& m_model;
    const EncodedImages& m_images;
    int m_maxTextureSize;
    ModelData* m_out;
    std::map<int, int> m_materials;                 // glTF material -> ours
    std::map<std::pair<int, bool>, int> m_textures; // (glTF texture, sRGB) -> ours
    std::map<int, std::shared_ptr<const ModelImage>> m_decoded; // glTF image -> pixels (null: failed)
    std::unordered_set<std::string> m_warned;                    // each warning line once
};

} // namespace lookbench
