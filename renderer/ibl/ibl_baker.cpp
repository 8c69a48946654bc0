#include "ibl/ibl_baker.h"

#include "image/box_downsample.h"
#include "math/prefilter_samples.h"

#include <cmath>
#include <memory>

namespace lookbench {
namespace {

bool isPowerOfTwo(int v) { return v > 0 && (v & (v - 1)) == 0; }
int log2Int(int v)
{
    int l = 0;
    while ((1 << (l + 1)) <= v)
        ++l;
    return l;
}
int groupsFor(int size) { return (size + 7) / 8; }
std::string cubeResolution(int size) { return std::to_string(size) + "x" + std::to_string(size) + "x6"; }

// Uniform locations, fixed by layout(location = N) in shaders/ibl/<pass>.comp.glsl: no name look-ups.
namespace equirect_to_cube { constexpr GLint kSize = 0, kSourceLod = 1; }
namespace downsample_cube { constexpr GLint kTargetSize = 0; }
namespace irradiance_convolve { constexpr GLint kSize = 0, kSourceSize = 1; }
namespace sh_project { constexpr GLint kSize = 0; }
namespace sh_reduce { constexpr GLint kGroups = 0; }
namespace irradiance_from_sh { constexpr GLint kSize = 0; }
namespace prefilter { constexpr GLint kSize = 0, kSampleCount = 1, kTargetSize = 2; }
namespace cube_to_lat_long { constexpr GLint kTargetSize = 0, kLod = 1; }
namespace brdf_lut { constexpr GLint kSize = 0, kSampleCount = 1; }

gl::Texture createCube(int size, int levels)
{
    gl::Texture cube = gl::createTexture(GL_TEXTURE_CUBE_MAP);
    glTextureStorage2D(cube.id(), levels, GL_RGBA32F, size, size);
    glTextureParameteri(cube.id(), GL_TEXTURE_MIN_FILTER, levels > 1 ? GL_LINEAR_MIPMAP_LINEAR : GL_LINEAR);
    glTextureParameteri(cube.id(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTextureParameteri(cube.id(), GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTextureParameteri(cube.id(), GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glTextureParameteri(cube.id(), GL_TEXTURE_WRAP_R, GL_CLAMP_TO_EDGE);
    glTextureParameteri(cube.id(), GL_TEXTURE_MAX_LEVEL, levels - 1);
    return cube;
}

// Pairs each pass with its timer so results are read only after all passes are queued.
struct TimedPass {
    PassReport report;
    std::unique_ptr<gl::FencedPassTimer> timer = std::make_unique<gl::FencedPassTimer>();
};

} // namespace

int BakeSettings::resolvedPrefilterLevels() const
{
    return prefilterLevels > 0 ? prefilterLevels : std::max(1, log2Int(prefilterSize) - 1);
}

int BakeSettings::prefilterSamplesAt(int mip) const
{
    const long long n = (long long)prefilterSamples << std::clamp(mip - 1, 0, 16);
    return int(std::min(n, 65536LL));
}

std::string validateBakeSettings(const BakeSettings& s)
{
    if (!isPowerOfTwo(s.cubeSize) || s.cubeSize < 8 || s.cubeSize > 2048)
        return "cube size must be a power of two in [8, 2048], got " + std::to_string(s.cubeSize);
    if (!isPowerOfTwo(s.prefilterSize) || s.prefilterSize > s.cubeSize || s.prefilterSize < 4)
        return "prefilter size must be a power of two in [4, cube size], got " + std::to_string(s.prefilterSize);
    if (s.resolvedPrefilterLevels() > log2Int(s.prefilterSize) + 1)
        return "too many prefilter levels for a " + std::to_string(s.prefilterSize) + " cube";
    if (s.prefilterSamples < 1 || s.prefilterSamples > 65536)
        return "prefilter samples must be in [1, 65536], got " + std::to_string(s.prefilterSamples);
    if (!isPowerOfTwo(s.irradianceSize) || s.irradianceSize > 256)
        return "irradiance size must be a power of two <= 256";
    if (!isPowerOfTwo(s.irradianceSourceSize) || s.irradianceSourceSize > s.cubeSize)
        return "irradiance source size must be a power of two <= cube size";
    return {};
}

IblBaker::IblBaker(ShaderLibrary& shaders) : m_shaders(shaders) {}

void IblBaker::environmentPass(const HdrImage& image, const BakeSettings& s, EnvironmentMaps& maps)
{
    // The source as a mipmapped 2D texture; its mips let the cube read a pre-averaged texel when
    // the HDRI has many more pixels per cube texel (no aliasing of small bright features).
    // A cube texel spans about (pi / 2) / size radians; a source pixel 2 pi / width at the equator.
    const float fullLod = std::max(0.0f, std::log2(float(image.width) / (4.0f * float(s.cubeSize))));
    // Trilinear reads at that LOD touch only levels floor(lod) and floor(lod) + 1. The levels above
    // are box-reduced on the CPU before the upload (the same 2x2 box chain for power-of-two sizes),
    // so a wide HDRI neither crosses the bus whole nor has the driver build its mip chain.
    const int skipped = std::min(int(fullLod), log2Int(std::max(image.width, image.height)));
    HdrImage reducedStorage;
    if (skipped > 0)
        reducedStorage = boxDownsample(image, skipped);
    const HdrImage& uploaded = skipped > 0 ? reducedStorage : image;
    const float sourceLod = std::max(0.0f, fullLod - float(skipped));
    const int sourceLevels =
        sourceLod > 0.0f ? std::min(log2Int(std::max(uploaded.width, uploaded.height)) + 1, 2) : 1;
    if (!m_source || m_sourceWidth != uploaded.width || m_sourceHeight != uploaded.height ||
        m_sourceLevels != sourceLevels) {
        m_source = gl::createTexture(GL_TEXTURE_2D);
        glTextureStorage2D(m_source.id(), sourceLevels, GL_RGB32F, uploaded.width, uploaded.height);
        glTextureParameteri(m_source.id(), GL_TEXTURE_MIN_FILTER, sourceLevels > 1 ? GL_LINEAR_MIPMAP_LINEAR : GL_LINEAR);
        glTextureParameteri(m_source.id(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        glTextureParameteri(m_source.id(), GL_TEXTURE_WRAP_S, GL_REPEAT);
        glTextureParameteri(m_source.id(), GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
        m_sourceWidth = uploaded.width;
        m_sourceHeight = uploaded.height;
        m_sourceLevels = sourceLevels;
    }
    const GLuint source = m_source.id();
    glTextureSubImage2D(source, 0, 0, 0, uploaded.width, uploaded.height, GL_RGB, GL_FLOAT, uploaded.pixels.data());
    if (sourceLevels > 1)
        glGenerateTextureMipmap(source);

    const int cubeLevels = log2Int(s.cubeSize) + 1;
    maps.environment = takeCube(s.cubeSize, cubeLevels);
    maps.environmentSize = s.cubeSize;
    const GLuint program = m_shaders.compute("ibl/equirect_to_cube.comp.glsl");
    glUseProgram(program);
    glProgramUniform1i(program, equirect_to_cube::kSize, s.cubeSize);
    glProgramUniform1f(program, equirect_to_cube::kSourceLod, sourceLod);
    glBindTextureUnit(0, source);
    glBindImageTexture(0, maps.environment.id(), 0, GL_TRUE, 0, GL_WRITE_ONLY, GL_RGBA32F);
    glDispatchCompute(groupsFor(s.cubeSize), groupsFor(s.cubeSize), 6);
    glMemoryBarrier(GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
    const GLuint downsample = m_shaders.compute("ibl/downsample_cube.comp.glsl");
    glUseProgram(downsample);
    for (int level = 1; level < cubeLevels; ++level) {
        const int size = std::max(1, s.cubeSize >> level);
        glProgramUniform1i(downsample, downsample_cube::kTargetSize, size);
        glBindImageTexture(0, maps.environment.id(), level - 1, GL_TRUE, 0, GL_READ_ONLY, GL_RGBA32F);
        glBindImageTexture(1, maps.environment.id(), level, GL_TRUE, 0, GL_WRITE_ONLY, GL_RGBA32F);
        glDispatchCompute(groupsFor(size), groupsFor(size), 6);
        glMemoryBarrier(GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
    }
    glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_TEXTURE_UPDATE_BARRIER_BIT);
}

void IblBaker::irradiancePass(const BakeSettings& s, EnvironmentMaps& maps)
{
    maps.irradiance = takeCube(s.irradianceSize, 1);
    maps.irradianceSize = s.irradianceSize;
    const int sourceLevel = log2Int(s.cubeSize / s.irradianceSourceSize);
    const int sourceSize = s.irradianceSourceSize;
    if (s.irradianceMethod == IrradianceMethod::CosineConvolution) {
        const GLuint program = m_shaders.compute("ibl/irradiance_convolve.comp.glsl");
        glUseProgram(program);
        glProgramUniform1i(program, irradiance_convolve::kSize, s.irradianceSize);
        glProgramUniform1i(program, irradiance_convolve::kSourceSize, sourceSize);
        glBindImageTexture(0, maps.irradiance.id(), 0, GL_TRUE, 0, GL_WRITE_ONLY, GL_RGBA32F);
        glBindImageTexture(1, maps.environment.id(), sourceLevel, GL_TRUE, 0, GL_READ_ONLY, GL_RGBA32F);
        glDispatchCompute(groupsFor(s.irradianceSize), groupsFor(s.irradianceSize), 6);
        glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
        return;
    }
    const int groups = groupsFor(sourceSize) * groupsFor(sourceSize) * 6;
    gl::Buffer partials = gl::createBuffer();
    glNamedBufferStorage(partials.id(), GLsizeiptr(groups) * 9 * sizeof(float) * 4, nullptr, 0);
    gl::Buffer coefficients = gl::createBuffer();
    glNamedBufferStorage(coefficients.id(), 9 * 4 * sizeof(float), nullptr, GL_DYNAMIC_STORAGE_BIT);

    GLuint program = m_shaders.compute("ibl/sh_project.comp.glsl");
    glUseProgram(program);
    glProgramUniform1i(program, sh_project::kSize, sourceSize);
    glBindImageTexture(0, maps.environment.id(), sourceLevel, GL_TRUE, 0, GL_READ_ONLY, GL_RGBA32F);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, partials.id());
    glDispatchCompute(groupsFor(sourceSize), groupsFor(sourceSize), 6);
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);

    program = m_shaders.compute("ibl/sh_reduce.comp.glsl");
    glUseProgram(program);
    glProgramUniform1i(program, sh_reduce::kGroups, groups);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, coefficients.id());
    glDispatchCompute(1, 1, 1);
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT);

    program = m_shaders.compute("ibl/irradiance_from_sh.comp.glsl");
    glUseProgram(program);
    glProgramUniform1i(program, irradiance_from_sh::kSize, s.irradianceSize);
    glBindImageTexture(0, maps.irradiance.id(), 0, GL_TRUE, 0, GL_WRITE_ONLY, GL_RGBA32F);
    glDispatchCompute(groupsFor(s.irradianceSize), groupsFor(s.irradianceSize), 6);
    glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);

    float values[9 * 4];
    glGetNamedBufferSubData(coefficients.id(), 0, sizeof values, values);
    for (int i = 0; i < 9; ++i)
        maps.irradianceSH[i] = glm::vec3(values[i * 4], values[i * 4 + 1], values[i * 4 + 2]);
}

int IblBaker::uploadPrefilterSamples(const BakeSettings& s, int mip, GLuint buffer) const
{
    const int levels = s.resolvedPrefilterLevels();
    const double roughness = levels > 1 ? double(mip) / (levels - 1) : 0.0;
    const float maxEnvLod = float(std::max(0, log2Int(s.cubeSize) - log2Int(std::max(1, s.prefilterMinSourceFace))));
    const auto set = prefilterSamples(roughness, unsigned(s.prefilterSamplesAt(mip)), s.cubeSize, maxEnvLod,
                                      s.prefilterLodBias);
    std::vector<float> packed;
    packed.reserve(set.size() * 8); // std430 PrefilterSample: vec4 direction + LOD, vec4 weight
    for (const auto& p : set)
        packed.insert(packed.end(), {p.direction.x, p.direction.y, p.direction.z, p.lod, p.weight, 0.0f, 0.0f, 0.0f});
    glNamedBufferSubData(buffer, 0, GLsizeiptr(packed.size() * sizeof(float)), packed.data());
    return int(set.size());
}

namespace {
gl::Buffer prefilterSampleBuffer(const BakeSettings& s)
{
    gl::Buffer samples = gl::createBuffer();
    glNamedBufferStorage(samples.id(), GLsizeiptr(s.prefilterSamplesAt(s.resolvedPrefilterLevels())) * 8 * sizeof(float),
                         nullptr, GL_DYNAMIC_STORAGE_BIT);
    return samples;
}
} // namespace

void IblBaker::prefilterPass(const BakeSettings& s, EnvironmentMaps& maps, std::vector<PassReport>* reports)
{
    const int levels = s.resolvedPrefilterLevels();
    maps.prefiltered = takeCube(s.prefilterSize, levels);
    maps.prefilterSize = s.prefilterSize;
    maps.prefilterLevels = levels;
    const GLuint program = m_shaders.compute("ibl/prefilter.comp.glsl");
    gl::Buffer samples = prefilterSampleBuffer(s);
    std::vector<TimedPass> passes(levels);
    for (int m = 0; m < levels; ++m) {
        const int size = std::max(1, s.prefilterSize >> m);
        const double roughness = levels > 1 ? double(m) / (levels - 1) : 0.0;
        PassReport& report = passes[m].report;
        report.name = "prefilter_" + std::to_string(m);
        report.resolution = cubeResolution(size);
        report.roughness = roughness;
        passes[m].timer->begin();
        if (m == 0) {
            // Roughness 0 is a mirror: the environment itself, at the prefilter's resolution.
            const int envLevel = log2Int(s.cubeSize / s.prefilterSize);
            glCopyImageSubData(maps.environment.id(), GL_TEXTURE_CUBE_MAP, envLevel, 0, 0, 0, maps.prefiltered.id(),
                               GL_TEXTURE_CUBE_MAP, 0, 0, 0, 0, size, size, 6);
            report.samples = 1;
        } else {
            const int count = uploadPrefilterSamples(s, m, samples.id());
            glUseProgram(program);
            glProgramUniform1i(program, prefilter::kSize, size);
            glProgramUniform1i(program, prefilter::kSampleCount, count);
            glBindTextureUnit(0, maps.environment.id());
            glBindImageTexture(0, maps.prefiltered.id(), m, GL_TRUE, 0, GL_WRITE_ONLY, GL_RGBA32F);
            glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 2, samples.id());
            glDispatchCompute(groupsFor(size), groupsFor(size), 6);
            // The next level rewrites the sample buffer: this dispatch must have read it first.
            glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT |
                            GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
            report.samples = s.prefilterSamplesAt(m);
        }
        passes[m].timer->end();
    }
    for (auto& p : passes) {
        p.report.gpuMs = p.timer->wallMilliseconds();
        p.report.timerQueryMs = p.timer->queryMilliseconds();
        if (reports)
            reports->push_back(p.report);
    }
}

EnvironmentMaps IblBaker::bake(const HdrImage& image, const BakeSettings& s, std::vector<PassReport>* reports)
{
    // Filtered lookups across face edges; core GL leaves it off by default.
    glEnable(GL_TEXTURE_CUBE_MAP_SEAMLESS);
    // Compile (or fetch from the cache) every program first, so pass timings hold only GPU work.
    for (const char* path : {"ibl/equirect_to_cube.comp.glsl", "ibl/downsample_cube.comp.glsl", "ibl/sh_project.comp.glsl", "ibl/sh_reduce.comp.glsl",
                             "ibl/irradiance_from_sh.comp.glsl", "ibl/prefilter.comp.glsl"})
        m_shaders.compute(path);
    if (s.irradianceMethod == IrradianceMethod::CosineConvolution)
        m_shaders.compute("ibl/irradiance_convolve.comp.glsl");
    EnvironmentMaps maps;
    PassReport sunReport; // issue 22: the sun split's detection and second environment pass
    HdrImage sunless;
    const HdrImage& source = s.splitSun ? sunSplitSource(image, maps, &sunless, sunReport) : image;
    // Without its sun the sky is smooth: the passes read a cube of half the size (at least the
    // prefilter's), which keeps the split's second environment pass within budget (docs/hdri-sun.md).
    BakeSettings passSettings = s;
    if (maps.sun.present)
        passSettings.cubeSize = std::max(s.prefilterSize, std::max(s.irradianceSourceSize, s.cubeSize / 2));
    const BakeSettings& ps = passSettings;
    TimedPass environment, irradiance;
    environment.timer->begin();
    environmentPass(source, ps, maps);
    environment.timer->end();
    irradiance.timer->begin();
    irradiancePass(ps, maps);
    irradiance.timer->end();
    std::vector<PassReport> prefilterReports;
    prefilterPass(ps, maps, &prefilterReports);
    if (maps.sun.present)
        finishSunSplit(image, s, maps, sunReport);

    environment.report.name = "environment";
    environment.report.resolution = cubeResolution(ps.cubeSize) + " +mips";
    environment.report.samples = 1;
    environment.report.gpuMs = environment.timer->wallMilliseconds();
    environment.report.timerQueryMs = environment.timer->queryMilliseconds();
    irradiance.report.name = "irradiance";
    irradiance.report.resolution = cubeResolution(s.irradianceSize);
    irradiance.report.samples = 6LL * s.irradianceSourceSize * s.irradianceSourceSize;
    irradiance.report.gpuMs = irradiance.timer->wallMilliseconds();
    irradiance.report.timerQueryMs = irradiance.timer->queryMilliseconds();
    if (reports) {
        reports->push_back(environment.report);
        reports->push_back(irradiance.report);
        reports->insert(reports->end(), prefilterReports.begin(), prefilterReports.end());
        if (s.splitSun)
            reports->push_back(sunReport);
    }
    return maps;
}

gl::Texture IblBaker::takeCube(int size, int levels)
{
    for (auto it = m_spareCubes.begin(); it != m_spareCubes.end(); ++it)
        if (it->size == size && it->levels == levels) {
            gl::Texture t = std::move(it->texture);
            m_spareCubes.erase(it);
            return t; // every level is rewritten by the pass that takes it
        }
    return createCube(size, levels);
}

void IblBaker::recycle(EnvironmentMaps&& maps)
{
    const auto keep = [&](gl::Texture& t, int size, int levels) {
        if (t && size > 0)
            m_spareCubes.push_back({std::move(t), size, levels});
    };
    keep(maps.environment, maps.environmentSize, log2Int(std::max(maps.environmentSize, 1)) + 1);
    keep(maps.prefiltered, maps.prefilterSize, maps.prefilterLevels);
    keep(maps.bakeSource, maps.bakeSourceSize, log2Int(std::max(maps.bakeSourceSize, 1)) + 1);
    keep(maps.irradiance, maps.irradianceSize, 1);
    constexpr size_t kMaxSpares = 6; // two bakes' worth: the maps in use and the ones being replaced
    while (m_spareCubes.size() > kMaxSpares)
        m_spareCubes.erase(m_spareCubes.begin());
    maps = EnvironmentMaps{};
}

namespace {
// A finished RGBA32F 2D target read back as RGB.
HdrImage readRgbImage(GLuint texture, int width, int height)
{
    HdrImage image;
    image.width = width;
    image.height = height;
    image.pixels.resize(size_t(width) * height);
    glGetTextureImage(texture, 0, GL_RGB, GL_FLOAT, GLsizei(image.pixels.size() * sizeof(glm::vec3)),
                      image.pixels.data());
    return image;
}
} // namespace

HdrImage IblBaker::cubeToLatLong(GLuint cube, int lod, int width, int height)
{
    glEnable(GL_TEXTURE_CUBE_MAP_SEAMLESS);
    gl::Texture target = gl::createTexture(GL_TEXTURE_2D);
    glTextureStorage2D(target.id(), 1, GL_RGBA32F, width, height);
    const GLuint program = m_shaders.compute("ibl/cube_to_lat_long.comp.glsl");
    glUseProgram(program);
    glProgramUniform2i(program, cube_to_lat_long::kTargetSize, width, height);
    glProgramUniform1f(program, cube_to_lat_long::kLod, float(lod));
    glBindTextureUnit(0, cube);
    glBindImageTexture(0, target.id(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA32F);
    glDispatchCompute(groupsFor(width), groupsFor(height), 1);
    glMemoryBarrier(GL_TEXTURE_UPDATE_BARRIER_BIT | GL_PIXEL_BUFFER_BARRIER_BIT);
    return readRgbImage(target.id(), width, height);
}

HdrImage IblBaker::prefilterToLatLong(const EnvironmentMaps& maps, const BakeSettings& settings, int mip, int width,
                                      int height)
{
    // After a sun split the prefilter was baked from the smaller sunless cube (issue 22).
    BakeSettings s = settings;
    if (maps.bakeSource)
        s.cubeSize = maps.bakeSourceSize;
    if (mip == 0)
        return cubeToLatLong(maps.prefiltered.id(), 0, width, height);
    glEnable(GL_TEXTURE_CUBE_MAP_SEAMLESS);
    gl::Texture target = gl::createTexture(GL_TEXTURE_2D);
    glTextureStorage2D(target.id(), 1, GL_RGBA32F, width, height);
    gl::Buffer samples = prefilterSampleBuffer(s);
    const int count = uploadPrefilterSamples(s, mip, samples.id());
    const GLuint program = m_shaders.compute("ibl/prefilter.comp.glsl", {{"LAT_LONG_TARGET", "1"}});
    glUseProgram(program);
    glProgramUniform2i(program, prefilter::kTargetSize, width, height);
    glProgramUniform1i(program, prefilter::kSampleCount, count);
    // The cube the prefilter was baked from: without the sun when it was split off (issue 22).
    glBindTextureUnit(0, maps.bakeSource ? maps.bakeSource.id() : maps.environment.id());
    glBindImageTexture(0, target.id(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA32F);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 2, samples.id());
    glDispatchCompute(groupsFor(width), groupsFor(height), 1);
    glMemoryBarrier(GL_TEXTURE_UPDATE_BARRIER_BIT | GL_PIXEL_BUFFER_BARRIER_BIT);
    return readRgbImage(target.id(), width, height);
}

std::vector<float> IblBaker::computeBrdfLutOnGpu(int size, unsigned samples, double* gpuMs)
{
    gl::Texture lut = gl::createTexture(GL_TEXTURE_2D);
    glTextureStorage2D(lut.id(), 1, GL_RG32F, size, size);
    const GLuint program = m_shaders.compute("ibl/brdf_lut.comp.glsl");
    gl::FencedPassTimer timer;
    timer.begin();
    glUseProgram(program);
    glProgramUniform1i(program, brdf_lut::kSize, size);
    glProgramUniform1ui(program, brdf_lut::kSampleCount, samples);
    glBindImageTexture(0, lut.id(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RG32F);
    glDispatchCompute(groupsFor(size), groupsFor(size), 1);
    glMemoryBarrier(GL_TEXTURE_UPDATE_BARRIER_BIT);
    timer.end();
    std::vector<float> table(size_t(size) * size * 2);
    glGetTextureImage(lut.id(), 0, GL_RG, GL_FLOAT, GLsizei(table.size() * sizeof(float)), table.data());
    if (gpuMs)
        *gpuMs = timer.wallMilliseconds();
    return table;
}

} // namespace lookbench
