#pragma once
// A Material as the PBR program consumes it: the std140 block, the texture set (one GL name per
// slot, 0 = absent; glTF models add a separate occlusion map and per-slot UVs) and the permutation
// bits the present maps switch on.

#include "material/material.h"
#include "render/gpu_uniforms.h"
#include "render/texture_cache.h"
#include "render/shader_key.h"

#include <array>

namespace lookbench::render {

struct MaterialTextures {
    std::array<GLuint, kTextureSlotCount> ids{}; // indexed by TextureSlot, 0: no map
    // glTF occlusion read from its own texture (unit kUnitOcclusion, R channel); 0: the ORM map's R
    // is the occlusion (edited materials, or glTF occlusion sharing the metallicRoughness image and UVs).
    GLuint occlusion = 0;
    // The slots use MaterialUniforms::uvSlots (own UV set and KHR_texture_transform) instead of the
    // one tiling/offset; uv1: some slot reads TEXCOORD_1.
    bool perSlotUvs = false;
    bool uv1 = false;
    // 1x1 white, bound in place of an empty lobe factor slot (isLobeFactorSlot): the factor alone.
    GLuint white = 0;
    GLuint operator[](TextureSlot s) const { return ids[size_t(s)]; }
};

MaterialUniforms materialUniforms(const Material& m);
// The same, with the flags that say which optional maps really loaded (anisotropy.w: a direction map
// is bound, so a map that failed to load reads as none rather than as whatever its unit held).
MaterialUniforms materialUniforms(const Material& m, const MaterialTextures& textures);
// Loads (or finds in the cache) every texture the material names; failures become 0 (absent). The ORM
// id is the ORM map packed with any separate roughness / metallic / occlusion map (orm_packing.h).
MaterialTextures resolveMaterialTextures(const Material& m, TextureCache& cache);
// `sceneKey` plus HAS_*_MAP for the maps present (HAS_OCCLUSION_MAP for textures.occlusion),
// HAS_TEXTURE_TRANSFORMS / HAS_UV1 for per-slot UVs, MATERIAL_TRANSMISSION when transmission > 0 and
// PARALLAX_SHADOWS when asked for (normalised away without a height map or a light).
ShaderKey materialKey(ShaderKey sceneKey, const Material& m, const MaterialTextures& textures);
// Binds the present maps to their units (render/gpu_uniforms.h); absent slots are left alone, the
// permutation never samples them, except the lobes' factor slots, which get textures.white.
void bindMaterialTextures(const MaterialTextures& textures);

} // namespace lookbench::render
