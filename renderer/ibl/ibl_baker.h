#pragma once
// The image-based-lighting bake on the GPU (compute shaders): lat-long HDRI -> environment cube with
// mips -> diffuse irradiance -> GGX-prefiltered specular mips. The BRDF LUT is scene-independent and
// lives in BrdfLut (computed at build time, embedded). Every pass has a CPU reference in renderer/math
// (ibl_reference.h); renderer/ibl/bake_validation.h measures how far the GPU result landed from it.

#include "gl/shader_library.h"
#include "ibl/environment_maps.h"
#include "image/hdr_image.h"

#include <string>
#include <vector>

namespace lookbench {

enum class IrradianceMethod {
    SphericalHarmonics, // SH9 projection of an environment mip, evaluated into the irradiance cube
    CosineConvolution,  // direct cosine-weighted sum over every texel of a low environment mip
};

struct BakeSettings {
    int cubeSize = 256;          // environment cube face edge (mip 0), a power of two in [8, 2048]
    // Prefiltered cube face edge at roughness 0, a power of two <= cubeSize. 128 (as the classic
    // tutorial pipeline) keeps the bake of a new HDRI within budget on llvmpipe (256 costs 4x in
    // the dominant mip 1); `lookbench bake --prefilter-size 256` for sharper mirrors.
    int prefilterSize = 128;
    int prefilterLevels = 0;     // 0: down to 4x4 faces, i.e. log2(prefilterSize) - 1
    // GGX samples per texel of mip 1 (filtered importance sampling). Each coarser mip doubles it while
    // its texel count falls 4x, so the rough mips, where a sun aliases worst, get the most samples
    // for half the cost of the mip before (prefilterSamplesAt).
    int prefilterSamples = 64;
    // Filtered importance sampling reads environment mip 0.5 log2(omega_s / omega_p) + lodBias
    // (Colbert & Krivanek use +1: one level blurrier than the sample footprint, against fireflies).
    float prefilterLodBias = 0.0f;
    // Coarsest environment mip a sample may read, as a face edge: reading bilinearly between the
    // centres of coarse box-filtered texels shrinks a gradient (docs/ibl.md), so rough lobes read no
    // coarser.
    int prefilterMinSourceFace = 16;
    int irradianceSize = 32;     // irradiance cube face edge
    IrradianceMethod irradianceMethod = IrradianceMethod::SphericalHarmonics;
    int irradianceSourceSize = 32; // face edge of the environment mip that SH projection / convolution reads
    // Issue 22: find the HDRI's sun (math/sun_detection.h) and bake irradiance and prefilter without
    // it (math/sun_split.h); the maps then carry it as EnvironmentMaps::sun. No sun found: as off.
    bool splitSun = false;
    int resolvedPrefilterLevels() const;
    // Samples per texel of prefilter mip m (m >= 1): prefilterSamples * 2^(m - 1), at most 65536.
    int prefilterSamplesAt(int mip) const;
};

// Returns "" or what is wrong with the settings (e.g. "--cube-size must be a power of two").
std::string validateBakeSettings(const BakeSettings& settings);

struct PassReport {
    std::string name;        // "environment", "irradiance", "prefilter_3"
    std::string resolution;  // "256x256x6"
    long long samples = 0;   // samples per texel
    double gpuMs = 0.0;      // time to complete the pass: wall clock between glFinish fences
    double timerQueryMs = 0.0; // GL_TIME_ELAPSED of the same commands (unreliable for compute on llvmpipe)
    double maxAbsError = -1; // against the CPU reference; -1 when not measured
    double rmsError = -1;
    double maxRelError = -1; // |gpu - ref| / max(ref, 1e-3 * mean of the source)
    double roughness = -1;   // prefilter mips only
    int referenceDirections = 0;
};

class IblBaker {
public:
    explicit IblBaker(ShaderLibrary& shaders);

    // Uploads `image` and runs every pass (settings must pass validateBakeSettings). Per-pass GPU
    // timings go to *reports when given.
    EnvironmentMaps bake(const HdrImage& image, const BakeSettings& settings, std::vector<PassReport>* reports = nullptr);

    // Hands back maps that nothing draws with any more (e.g. the environment a new bake replaced):
    // the next bakes of the same sizes write into their textures instead of allocating, which spares
    // llvmpipe a fresh cube's first-touch page faults (measured: docs/performance.md). Keeps at
    // most two bakes' worth of textures.
    void recycle(EnvironmentMaps&& maps);

    // Resamples mip `lod` of a cube map into a width x height lat-long image (GPU, bilinear).
    HdrImage cubeToLatLong(GLuint cube, int lod, int width, int height);
    // Prefilter mip `mip` of `maps` evaluated afresh at the centres of a width x height lat-long image
    // (the same samples as the cube's mip): bilinear resampling of a 4x4-face mip would add several
    // percent to the bake files. Mip 0 is the environment itself, resampled.
    HdrImage prefilterToLatLong(const EnvironmentMaps& maps, const BakeSettings& settings, int mip, int width,
                                int height);

    // The GPU BRDF LUT pass (the embedded table is its CPU twin): size x size (A, B) in GPU layout.
    std::vector<float> computeBrdfLutOnGpu(int size, unsigned samples, double* gpuMs = nullptr);

private:
    void environmentPass(const HdrImage& image, const BakeSettings& s, EnvironmentMaps& maps);
    // splitSun: detects the sun, bakes the environment cube of the image without it into maps (the
    // passes' source) and returns the detection; maps.environment is replaced by the whole image's
    // cube after the passes (finishSunSplit).
    // Issue 22 (ibl/sun_split_bake.cpp): with splitSun, detects the sun and returns the image the
    // passes bake from (`image` less its disc, kept in *sunless; `image` when no sun was found),
    // setting maps.sun; finishSunSplit then keeps that cube as maps.bakeSource and bakes the whole
    // image's cube as maps.environment (the sky and the reference see the real HDRI).
    const HdrImage& sunSplitSource(const HdrImage& image, EnvironmentMaps& maps, HdrImage* sunless, PassReport& report);
    void finishSunSplit(const HdrImage& image, const BakeSettings& s, EnvironmentMaps& maps, PassReport& report);
    void irradiancePass(const BakeSettings& s, EnvironmentMaps& maps);
    // Fills `buffer` with mip m's samples (math/prefilter_samples.h), std430 layout; returns the count.
    int uploadPrefilterSamples(const BakeSettings& s, int mip, GLuint buffer) const;
    void prefilterPass(const BakeSettings& s, EnvironmentMaps& maps, std::vector<PassReport>* reports);
    gl::Texture takeCube(int size, int levels);
    ShaderLibrary& m_shaders;
    struct SpareCube {
        gl::Texture texture;
        int size = 0;
        int levels = 0;
    };
    std::vector<SpareCube> m_spareCubes;
    // The lat-long source of the last bake, kept for the next HDRI of the same size (the upload
    // overwrites it; its allocation is what costs).
    gl::Texture m_source;
    int m_sourceWidth = 0, m_sourceHeight = 0, m_sourceLevels = 0;
};

} // namespace lookbench
