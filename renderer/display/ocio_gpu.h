#pragma once
// The GPU half of an OCIO display processor: OCIO writes a GLSL 4.x function `OCIODisplay(vec4)` with
// resources prefixed "ocio_"; this uploads its LUTs to textures of their own and feeds its uniforms.
// Exposure and gamma are OCIO dynamic properties, i.e. uniforms: changing them recompiles nothing.

#include "display/ocio_config.h"
#include "gl/gl_objects.h"

#include <memory>
#include <string>
#include <vector>

namespace lookbench {

class OcioGpuTransform {
public:
    // nullptr and *error (naming the display/view) if the processor cannot be made or has no GPU form.
    static std::unique_ptr<OcioGpuTransform> create(const OcioConfig& config, const std::string& display,
                                                    const std::string& view, const std::string& look,
                                                    std::string* error);

    // OCIO's shader text: uniforms, samplers and `vec4 OCIODisplay(vec4 inPixel)`. No #version line.
    const std::string& shaderText() const { return m_shaderText; }
    size_t textureCount() const { return m_textures.size(); }

    // Call once after linking `program` (the program that includes shaderText()): finds its uniforms.
    void attachProgram(GLuint program);
    // Sets the dynamic properties and uploads every uniform, binds the LUTs to units firstUnit, firstUnit+1...
    void bind(float exposureEV, float gamma, GLuint firstUnit);

private:
    OcioGpuTransform() = default;
    struct Lut {
        gl::Texture texture;
        GLenum target = GL_TEXTURE_2D;
        std::string samplerName;
        GLint location = -1;
    };
    struct Uniform {
        std::string name;
        OCIO::GpuShaderDesc::UniformData data;
        GLint location = -1;
    };
    OCIO::GpuShaderDescRcPtr m_desc;
    std::string m_shaderText;
    std::vector<Lut> m_textures;
    std::vector<Uniform> m_uniforms;
    GLuint m_program = 0;
};

} // namespace lookbench
