#include "render/shadow_depth_variant.h"

namespace lookbench::render {

unsigned shadowDepthVariant(const ShaderKey& casterKey)
{
    unsigned v = casterKey.has(ShaderFeature::AlphaMask)    ? kShadowAlphaMask
                 : casterKey.has(ShaderFeature::AlphaBlend) ? kShadowAlphaDither
                                                            : 0u;
    if (v == 0u)
        return 0u; // opaque: no texture, no material, no UV
    if (casterKey.has(ShaderFeature::HasBaseColorMap))
        v |= kShadowBaseColorMap;
    if (casterKey.has(ShaderFeature::HasTextureTransforms))
        v |= kShadowTextureTransforms;
    if (casterKey.has(ShaderFeature::HasUv1))
        v |= kShadowUv1;
    return v;
}

ShaderDefines shadowDepthDefines(unsigned variant)
{
    ShaderDefines d;
    if (variant & kShadowAlphaMask)
        d["SHADOW_ALPHA_MASK"] = "1";
    if (variant & kShadowAlphaDither)
        d["SHADOW_ALPHA_DITHER"] = "1";
    if (variant & kShadowBaseColorMap)
        d["HAS_BASE_COLOR_MAP"] = "1";
    if (variant & kShadowTextureTransforms)
        d["HAS_TEXTURE_TRANSFORMS"] = "1";
    if (variant & kShadowUv1)
        d["HAS_UV1"] = "1";
    return d;
}

} // namespace lookbench::render
