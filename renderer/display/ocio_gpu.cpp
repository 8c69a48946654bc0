#include "display/ocio_gpu.h"

namespace lookbench {
namespace {
GLenum filterFor(OCIO::Interpolation interpolation)
{
    return interpolation == OCIO::INTERP_NEAREST ? GL_NEAREST : GL_LINEAR;
}

void clampAndFilter(GLuint texture, OCIO::Interpolation interpolation)
{
    glTextureParameteri(texture, GL_TEXTURE_MIN_FILTER, GLint(filterFor(interpolation)));
    glTextureParameteri(texture, GL_TEXTURE_MAG_FILTER, GLint(filterFor(interpolation)));
    glTextureParameteri(texture, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTextureParameteri(texture, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glTextureParameteri(texture, GL_TEXTURE_WRAP_R, GL_CLAMP_TO_EDGE);
}
} // namespace

std::unique_ptr<OcioGpuTransform> OcioGpuTransform::create(const OcioConfig& config, const std::string& display,
                                                           const std::string& view, const std::string& look,
                                                           std::string* error)
{
    auto processor = config.displayProcessor(display, view, look, error);
    if (!processor)
        return nullptr;
    std::unique_ptr<OcioGpuTransform> t(new OcioGpuTransform);
    try {
        t->m_desc = OCIO::GpuShaderDesc::CreateShaderDesc();
        t->m_desc->setLanguage(OCIO::GPU_LANGUAGE_GLSL_4_0);
        t->m_desc->setFunctionName("OCIODisplay");
        t->m_desc->setResourcePrefix("ocio_");
        processor->getDefaultGPUProcessor()->extractGpuShaderInfo(t->m_desc);
    } catch (const std::exception& e) {
        if (error)
            *error = config.source() + ": " + display + " / " + view + ": no GPU shader: " + e.what();
        return nullptr;
    }
    t->m_shaderText = t->m_desc->getShaderText();

    for (unsigned i = 0; i < t->m_desc->getNumTextures(); ++i) {
        const char* textureName = nullptr;
        const char* samplerName = nullptr;
        unsigned width = 0, height = 0;
        OCIO::GpuShaderDesc::TextureType channel = OCIO::GpuShaderDesc::TEXTURE_RGB_CHANNEL;
        OCIO::Interpolation interpolation = OCIO::INTERP_LINEAR;
        t->m_desc->getTexture(i, textureName, samplerName, width, height, channel, interpolation);
        const float* values = nullptr;
        t->m_desc->getTextureValues(i, values);
        const bool red = channel == OCIO::GpuShaderDesc::TEXTURE_RED_CHANNEL;
        Lut lut;
        // OCIO declares a sampler1D for a one-row LUT and a sampler2D for a longer one folded into rows.
        lut.target = height > 1 ? GL_TEXTURE_2D : GL_TEXTURE_1D;
        lut.texture = gl::createTexture(lut.target);
        lut.samplerName = samplerName;
        const GLuint id = lut.texture.id();
        if (lut.target == GL_TEXTURE_2D) {
            glTextureStorage2D(id, 1, red ? GL_R32F : GL_RGB32F, GLsizei(width), GLsizei(height));
            glTextureSubImage2D(id, 0, 0, 0, GLsizei(width), GLsizei(height), red ? GL_RED : GL_RGB, GL_FLOAT, values);
        } else {
            glTextureStorage1D(id, 1, red ? GL_R32F : GL_RGB32F, GLsizei(width));
            glTextureSubImage1D(id, 0, 0, GLsizei(width), red ? GL_RED : GL_RGB, GL_FLOAT, values);
        }
        clampAndFilter(id, interpolation);
        t->m_textures.push_back(std::move(lut));
    }
    for (unsigned i = 0; i < t->m_desc->getNum3DTextures(); ++i) {
        const char* textureName = nullptr;
        const char* samplerName = nullptr;
        unsigned edge = 0;
        OCIO::Interpolation interpolation = OCIO::INTERP_LINEAR;
        t->m_desc->get3DTexture(i, textureName, samplerName, edge, interpolation);
        const float* values = nullptr;
        t->m_desc->get3DTextureValues(i, values);
        Lut lut;
        lut.target = GL_TEXTURE_3D;
        lut.texture = gl::createTexture(GL_TEXTURE_3D);
        lut.samplerName = samplerName;
        glTextureStorage3D(lut.texture.id(), 1, GL_RGB32F, GLsizei(edge), GLsizei(edge), GLsizei(edge));
        glTextureSubImage3D(lut.texture.id(), 0, 0, 0, 0, GLsizei(edge), GLsizei(edge), GLsizei(edge), GL_RGB,
                            GL_FLOAT, values);
        clampAndFilter(lut.texture.id(), interpolation);
        t->m_textures.push_back(std::move(lut));
    }
    for (unsigned i = 0; i < t->m_desc->getNumUniforms(); ++i) {
        Uniform u;
        u.name = t->m_desc->getUniform(i, u.data);
        t->m_uniforms.push_back(std::move(u));
    }
    return t;
}

void OcioGpuTransform::attachProgram(GLuint program)
{
    // The uniform convention's one exception: OCIO names its own uniforms, looked up once per program here.
    m_program = program;
    for (auto& lut : m_textures)
        lut.location = glGetUniformLocation(program, lut.samplerName.c_str());
    for (auto& u : m_uniforms)
        u.location = glGetUniformLocation(program, u.name.c_str());
}

void OcioGpuTransform::bind(float exposureEV, float gamma, GLuint firstUnit)
{
    OcioConfig::setDynamicProperties(m_desc, exposureEV, gamma);
    for (size_t i = 0; i < m_textures.size(); ++i) {
        const GLuint unit = firstUnit + GLuint(i);
        glBindTextureUnit(unit, m_textures[i].texture.id());
        // The host sampler (unit 0's) must not filter OCIO's LUTs: unbind any sampler object here.
        glBindSampler(unit, 0);
        if (m_textures[i].location >= 0)
            glProgramUniform1i(m_program, m_textures[i].location, GLint(unit));
    }
    // Locations of uniforms the compiler dropped are -1, which GL ignores.
    for (const auto& u : m_uniforms) {
        switch (u.data.m_type) {
        case OCIO::UNIFORM_DOUBLE:
            glProgramUniform1f(m_program, u.location, float(u.data.m_getDouble()));
            break;
        case OCIO::UNIFORM_BOOL:
            glProgramUniform1i(m_program, u.location, u.data.m_getBool() ? 1 : 0);
            break;
        case OCIO::UNIFORM_FLOAT3: {
            const auto v = u.data.m_getFloat3();
            glProgramUniform3f(m_program, u.location, v[0], v[1], v[2]);
            break;
        }
        case OCIO::UNIFORM_VECTOR_FLOAT:
            glProgramUniform1fv(m_program, u.location, GLsizei(u.data.m_vectorFloat.m_getSize()),
                                u.data.m_vectorFloat.m_getVector());
            break;
        case OCIO::UNIFORM_VECTOR_INT:
            glProgramUniform1iv(m_program, u.location, GLsizei(u.data.m_vectorInt.m_getSize()),
                                u.data.m_vectorInt.m_getVector());
            break;
        case OCIO::UNIFORM_UNKNOWN:
            break;
        }
    }
}

} // namespace lookbench
