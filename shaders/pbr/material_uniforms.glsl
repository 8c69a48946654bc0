// Per-material data (UBO binding 2), std140; C++ mirror: MaterialUniforms in
// renderer/render/gpu_uniforms.h. Sliders change these values only, never the program.
layout(std140, binding = 2) uniform MaterialUniforms {
    vec4 uBaseColorFactor; // rgb linear, a: opacity
    vec4 uSurface;         // x metallic, y perceptual roughness, z AO strength, w normal strength
    vec4 uParallax;        // x depth scale (UV units), y min steps, z max steps, w normal-map green sign
    vec4 uEmissive;        // rgb: colour * strength, w: alpha cutoff (ALPHA_MASK)
    vec4 uOptics;          // x IOR, y transmission, z specular occlusion amount, w dielectric f0 from the IOR
    vec4 uUvTransform;     // xy tiling, zw offset (the vertex stage; not under HAS_TEXTURE_TRANSFORMS)
    vec4 uUvSlots[32];     // per UV_* slot (kUvSlotCount 16) two rows of its 2x3 UV matrix; row 0 w: UV set (material_info.glsl)
    vec4 uClearcoat;       // x factor, y perceptual roughness factor, z coat normal-map strength (MATERIAL_CLEARCOAT)
    vec4 uSheen;           // rgb colour, a perceptual roughness factor (MATERIAL_SHEEN)
    vec4 uSpecular;        // rgb IOR's F0 x colour factor (unclamped), a specular factor (MATERIAL_SPECULAR)
    vec4 uVolume;          // rgb absorption coefficient per mesh unit, a thickness factor (MATERIAL_VOLUME)
    vec4 uAnisotropy;      // x strength, y cos(rotation), z sin(rotation), w 1 with a map (MATERIAL_ANISOTROPY)
    vec4 uIridescence;     // x factor, y film IOR, z thickness minimum, w maximum in nm (MATERIAL_IRIDESCENCE)
};

layout(binding = 0) uniform sampler2D uBaseColorMap; // sRGB decoded by the sampler (GL_SRGB8_ALPHA8)
layout(binding = 1) uniform sampler2D uOrmMap;       // R AO, G roughness, B metallic; raw
layout(binding = 2) uniform sampler2D uNormalMap;    // tangent space, raw
layout(binding = 3) uniform sampler2D uHeightMap;    // 1 highest, 0 deepest; raw
layout(binding = 4) uniform sampler2D uEmissiveMap;  // sRGB decoded
layout(binding = 9) uniform sampler2D uOcclusionMap; // R occlusion; raw (HAS_OCCLUSION_MAP)
layout(binding = 10) uniform sampler2D uClearcoatNormalMap; // the coat's tangent-space normals; raw
layout(binding = 16) uniform sampler2D uThicknessMap; // G: thickness times the factor (HAS_THICKNESS_MAP); raw
// The lobes' factor textures (glTF's channels), sampled under their lobe's bit; 1x1 white when empty.
layout(binding = 18) uniform sampler2D uClearcoatMap;          // R x clearcoat factor; raw
layout(binding = 19) uniform sampler2D uClearcoatRoughnessMap; // G x coat roughness factor; raw
layout(binding = 20) uniform sampler2D uSheenColorMap;         // RGB x sheen colour; sRGB decoded
layout(binding = 21) uniform sampler2D uSheenRoughnessMap;     // A x sheen roughness factor; raw
layout(binding = 22) uniform sampler2D uSpecularMap;           // A x specular factor; raw
layout(binding = 23) uniform sampler2D uSpecularColorMap;      // RGB x specular colour; sRGB decoded
// KHR_materials_iridescence's factor textures (MATERIAL_IRIDESCENCE); 1x1 white when empty.
layout(binding = 27) uniform sampler2D uIridescenceMap;          // R x iridescence factor; raw
layout(binding = 28) uniform sampler2D uIridescenceThicknessMap; // G: minimum..maximum thickness; raw
