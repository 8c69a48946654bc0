#pragma once
// A glTF model as the renderer consumes it: CPU-side, no GL. gltf_loader.h fills it; the scene
// renderer uploads it (primitives -> vertex/index buffers, textures -> GL textures with the given
// sampler state) and draws the instances.

#include "material/material.h"
#include "geometry/mesh_data.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace lookbench {

// Decoded pixels of one glTF image, shared by every texture that uses the image (no copies).
struct ModelImage {
    std::string name;              // the image's uri, or its name, or "image <n>"
    int width = 0;
    int height = 0;
    int channels = 4;              // always RGBA (grey and grey+alpha are expanded, alpha 1 is added)
    int bytesPerChannel = 1;       // 1: uint8, 2: uint16, 4: float32 (native byte order)
    std::vector<std::uint8_t> pixels; // width * height * channels * bytesPerChannel, row 0 = TOP of the file
};

// One glTF texture: an image plus how to sample it. The GL enums are the glTF sampler values as is.
struct ModelTexture {
    std::shared_ptr<const ModelImage> image;
    bool srgb = false;             // true for base colour and emissive (decode sRGB -> linear on sampling)
    int wrapS = 0x2901;            // GL_REPEAT; or GL_CLAMP_TO_EDGE 0x812F, GL_MIRRORED_REPEAT 0x8370
    int wrapT = 0x2901;
    int minFilter = 0x2703;        // GL_LINEAR_MIPMAP_LINEAR when the file leaves it undefined
    int magFilter = 0x2601;        // GL_LINEAR
    bool mipmaps = true;           // minFilter is one of the *_MIPMAP_* filters: build the mip chain
};

// Where one material slot reads its texture.
struct ModelTextureBinding {
    int texture = -1;              // index into ModelData::textures, -1: none
    int texCoord = 0;              // 0: Vertex::uv0, 1: Vertex::uv1
    glm::mat3 uvTransform{1.0f};   // KHR_texture_transform: uv' = (uvTransform * vec3(uv, 1)).xy
};

struct ModelMaterial {
    // Factors in our terms: baseColor (rgb of baseColorFactor), metallic, roughness, aoStrength
    // (occlusion strength), normalStrength (normal scale), emissiveColor, emissiveStrength
    // (KHR_materials_emissive_strength), ior (KHR_materials_ior). The texture paths stay empty:
    // the bindings below name the textures.
    Material material;
    glm::vec4 baseColorFactor{1.0f}; // rgba, linear; alpha multiplies the texture's alpha
    ModelTextureBinding baseColor;   // sRGB rgba
    // The file's own metallicRoughness (B metallic, G roughness) and occlusion (R) textures, each with
    // its texCoord and transform, no pixels combined: what the renderer samples (render/model_gpu.h).
    // When both name one image with the same UVs the renderer samples that texture once as ORM.
    bool ormSharedImage = false;     // the file stored occlusion and metallicRoughness in one image
    ModelTextureBinding metallicRoughness;
    ModelTextureBinding occlusion;
    ModelTextureBinding normal;      // linear; scale is material.normalStrength
    ModelTextureBinding emissive;    // sRGB rgb
    // The lobes' textures (KHR_materials_clearcoat / _sheen / _specular), glTF's channels, each
    // multiplying its factor in material; sRGB for the two colours.
    ModelTextureBinding clearcoat, clearcoatRoughness, clearcoatNormal;
    ModelTextureBinding sheenColor, sheenRoughness;
    ModelTextureBinding specular, specularColor;
    // KHR_materials_volume's thicknessTexture (G times the thickness factor) and
    // KHR_materials_anisotropy's anisotropyTexture (RG direction in [-1, 1] tangent space, B times
    // the strength): raw data, sampled only under their lobe's bit.
    ModelTextureBinding thickness, anisotropy;
    // KHR_materials_iridescence's iridescenceTexture (R times the factor) and iridescenceThicknessTexture
    // (G from the thickness minimum to maximum): raw data, sampled only under MATERIAL_IRIDESCENCE.
    ModelTextureBinding iridescence, iridescenceThickness;
    AlphaMode alphaMode = AlphaMode::Opaque;
    float alphaCutoff = 0.5f;        // AlphaMode::Mask: fragments with alpha < cutoff are discarded
    bool doubleSided = false;        // true: no back-face culling, back faces shade with the flipped normal
    bool unlit = false;              // reserved; KHR_materials_unlit is listed as unsupported for now
};

struct ModelPrimitive {
    MeshData mesh;                   // local space; mesh.boundsMin/Max are local bounds
    int material = -1;               // index into ModelData::materials, -1: the glTF default material
    std::string name;                // "mesh <m> (\"<name>\") primitive <p>" for messages and the UI
};

// The node hierarchy, flattened: one entry per (node, primitive of its mesh) in the chosen scene.
struct ModelInstance {
    int primitive = -1;              // index into ModelData::primitives
    glm::mat4 world{1.0f};           // local -> model space (product of the node path's matrices)
    bool mirrored = false;           // det(world) < 0: front faces are clockwise for this instance
};

struct ModelData {
    std::string path;
    std::vector<ModelPrimitive> primitives;
    std::vector<ModelMaterial> materials;
    std::vector<ModelTexture> textures;
    std::vector<ModelInstance> instances;
    std::vector<std::string> cameras;  // one line per glTF camera, e.g. "Camera (perspective, yfov 39.6 deg)"
    std::string sceneName;             // the scene that was loaded
    glm::vec3 boundsMin{0.0f};         // model space, over all instances; both 0 when there are none
    glm::vec3 boundsMax{0.0f};
    std::vector<std::string> warnings; // skipped parts, unsupported extensions, repairs, one per line

    // Bytes the GPU copy needs: vertex and index buffers plus every texture a material slot samples,
    // with its mip chain (4/3 of the base level) at the decoded format. Images shared by textures are
    // counted once (ModelGpu uploads one GL texture per glTF texture, so two samplers of one image
    // cost twice there).
    size_t gpuBytesEstimate() const;
    size_t triangleCount() const;      // over instances (what is drawn), triangles only
};

// Indices into ModelData::instances of the instances with AlphaMode::Blend materials, sorted back to
// front (largest distance first) by the distance from `cameraPosition` (model space) to the centre of
// each instance's world-space bounding box. Ties keep file order.
std::vector<int> sortBlendInstances(const ModelData& model, const glm::vec3& cameraPosition);

// Camera framing of the model's bounds: the look-at target (bounds centre) and the distance at which
// the bounding sphere fits a vertical field of view of `fovYDegrees` (and a square aspect).
struct ModelFraming {
    glm::vec3 target{0.0f};
    float distance = 1.0f;
    float radius = 0.0f;             // bounding sphere radius
};
ModelFraming frameModel(const ModelData& model, float fovYDegrees);

// World-space bounds of `localMin/localMax` under `world` (the 8 transformed corners).
void transformBounds(const glm::mat4& world, const glm::vec3& localMin, const glm::vec3& localMax,
                     glm::vec3* outMin, glm::vec3* outMax);

} // namespace lookbench
