#pragma once
// The sun split judged in the shaded image (issue 22, docs/hdri-sun.md): the real-time preview sphere
// against the reference mode (which integrates the whole HDRI, sun included), as the RMS of the
// relative luminance difference over the sphere's pixels, for a dielectric and a metal at roughness
// 0.1, 0.5 and 0.9, with the default bake unsplit and split; and both bakes' times. The reference is
// accumulated as two independent halves, so its own noise is measured too (and reported).
// `lookbench bench --only hdriSun` prints the table; tests/bench/test_sun_split_accuracy.cpp bounds it.

#include "gl/shader_library.h"
#include "ibl/ibl_baker.h"
#include "image/hdr_image.h"
#include "material/material.h"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace lookbench::bench {

struct SunSplitEnvironment {
    std::string name;
    HdrImage image;
};

// `sunHdri` (a HDRI with a sun, e.g. sunset.exr) under `name`, then two synthetic sun-and-sky
// environments (math/sun_sky.h, 1024 x 512) with suns of 0.5 and 3 degrees radius.
std::vector<SunSplitEnvironment> sunSplitEnvironments(const std::string& name, HdrImage sunHdri);

// A material of the table; each row sets its roughness on the lobe named by `roughnessOf`.
struct SunSplitMaterial {
    enum class RoughnessOf { Base, Clearcoat, Sheen };
    std::string name;
    Material material;
    RoughnessOf roughnessOf = RoughnessOf::Base;
};
// A grey dielectric and a copper metal (the table).
std::vector<SunSplitMaterial> sunSplitBaseMaterials();
// A red paint under a clear coat (its coat roughness varies) and a dark velvet with a white sheen
// (its sheen roughness varies), both on a dielectric base of roughness 0.5: the layered lobes.
std::vector<SunSplitMaterial> sunSplitLayeredMaterials();

struct SunSplitSettings {
    int size = 64;               // the frame, square; the sphere fills about 80 % of its height
    int referenceSamples = 1024; // per pixel, in two halves
    int bakeRuns = 1;            // bakes timed per variant (the median is reported)
    std::vector<SunSplitMaterial> materials = sunSplitBaseMaterials();
    std::vector<float> roughnesses{0.1f, 0.5f, 0.9f};
    // Also split the split's error into its sun and its remaining environment (SunSplitRow::breakdown):
    // a second reference, of the HDRI less its sun, per row.
    bool breakdown = false;
    BakeSettings bake; // both bakes' settings (the split one with splitSun on); the defaults by default
};

// Where the split's error comes from (relative to the whole reference pixel, RMS over the sphere):
// the remaining environment (the split's maps with the sun off, against the reference of the HDRI
// less its sun), the sun (the split's sun light alone, against the difference of the two
// references), and the whole split's error on the sphere's rim (N.V < 0.6) and centre apart.
struct SunSplitBreakdown {
    double remaining = 0.0, sun = 0.0, rim = 0.0, centre = 0.0;
    double remainingNoise = 0.0; // the sunless reference's own noise
    int rimPixels = 0, centrePixels = 0;
};

struct SunSplitRow {
    std::string environment, material;
    float roughness = 0.0f;
    double unsplit = 0.0, split = 0.0; // RMS relative luminance difference to the reference
    double referenceNoise = 0.0;       // the reference's own RMS relative noise (estimated from its halves)
    double splitVsUnsplit = 0.0;       // RMS relative difference of the split real-time image to the unsplit one
    // The split with RenderOptions::sampledSpecular (the lobe by 64 importance-sampled taps), same reference.
    double splitSampled = 0.0;
    bool hasBreakdown = false;
    SunSplitBreakdown breakdown;
    // The real-time error without the reference's noise: sqrt(rms^2 - noise^2) (the two are independent).
    double unsplitDenoised() const;
    double splitDenoised() const;
    double splitSampledDenoised() const;
    int pixels = 0;
};

struct SunSplitEnvironmentReport {
    std::string name, sun; // describeSun()
    bool found = false;
    double bakeMsUnsplit = 0.0, bakeMsSplit = 0.0; // wall clock between glFinish fences, median
};

struct SunSplitReport {
    std::vector<SunSplitEnvironmentReport> environments;
    std::vector<SunSplitRow> rows;
};

// Needs a current GL 4.5 context.
SunSplitReport measureSunSplit(ShaderLibrary& shaders, const std::vector<SunSplitEnvironment>& environments,
                               const SunSplitSettings& settings = {});
nlohmann::json toJson(const SunSplitReport& report);

} // namespace lookbench::bench
