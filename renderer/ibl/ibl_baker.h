#pragma once
// The image-based-lighting bake on the GPU (compute shaders): lat-long HDRI -> environment cube with
// mips -> diffuse irradiance -> GGX-prefiltered specular mips. The BRDF LUT is scene-independent and
// lives in BrdfLut (computed once, cached). Every pass has a CPU reference in renderer/math.

#include "gl/shader_library.h"
#include "ibl/environment_maps.h"
#include "image/hdr_image.h"

#include <string>
#include <vector>

namespace lookbench {

enum class IrradianceMethod {
    SphericalHarmonics, // SH9 projection of the environment, evaluated into the irradiance cube
    CosineConvolution,  // direct cosine-weighted integration over a low mip of the environment
};

struct BakeSettings {
    int cubeSize = 256;          // environment cube face edge (mip 0)
    int prefilterSize = 128;     // prefiltered cube face edge (mip 0, roughness 0)
    int prefilterLevels = 0;     // 0: log2(prefilterSize) + 1 - 2 (down to 4x4 faces)
    int prefilterSamples = 64;   // GGX samples per texel (filtered importance sampling)
    int irradianceSize = 32;     // irradiance cube face edge
    IrradianceMethod irradianceMethod = IrradianceMethod::SphericalHarmonics;
    int irradianceSourceSize = 32; // face edge of the environment mip the cosine convolution reads
};

struct PassReport {
    std::string name;        // "environment", "irradiance", "prefilter_3", "brdf_lut"
    std::string resolution;  // "256x256x6"
    long long samples = 0;   // samples per texel
    double gpuMs = 0.0;      // GL_TIME_ELAPSED
    double maxAbsError = -1; // against the CPU reference; -1 when not measured
    double rmsError = -1;
    double roughness = -1;   // prefilter mips only
};

class IblBaker {
public:
    explicit IblBaker(ShaderLibrary& shaders);

    // Uploads `image` and runs every pass. Per-pass GPU timings go to *reports when given.
    EnvironmentMaps bake(const HdrImage& image, const BakeSettings& settings, std::vector<PassReport>* reports = nullptr);

private:
    ShaderLibrary& m_shaders;
};

} // namespace lookbench
