#include "ibl/bake_output.h"

#include "core/atomic_file.h"
#include "ibl/brdf_lut.h"

#include <charconv>
#include <filesystem>
#include <system_error>

namespace lookbench {
namespace fs = std::filesystem;

namespace {
std::vector<float> flatten(const HdrImage& image)
{
    std::vector<float> rgb;
    rgb.reserve(image.pixels.size() * 3);
    for (const auto& p : image.pixels)
        rgb.insert(rgb.end(), {p.r, p.g, p.b});
    return rgb;
}

// Shortest text that reads back as the same double (1/3 must not become "0.333333").
std::string roundTripString(double v)
{
    char buffer[32];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, v);
    return std::string(buffer, result.ptr);
}

const char* methodName(IrradianceMethod m)
{
    return m == IrradianceMethod::SphericalHarmonics ? "sh9" : "cosine-convolution";
}
} // namespace

nlohmann::json bakeReportJson(const std::vector<PassReport>& reports, const BakeOutputInfo& info)
{
    nlohmann::json passes = nlohmann::json::array();
    for (const auto& r : reports) {
        nlohmann::json p = {{"name", r.name}, {"resolution", r.resolution}, {"samples", r.samples}, {"gpuMs", r.gpuMs}, {"timerQueryMs", r.timerQueryMs}};
        if (r.maxAbsError >= 0) {
            p["maxAbsError"] = r.maxAbsError;
            p["rmsError"] = r.rmsError;
            p["maxRelError"] = r.maxRelError;
            p["referenceDirections"] = r.referenceDirections;
        }
        if (r.roughness >= 0) {
            p["roughness"] = r.roughness;
            p["file"] = r.name + ".exr";
        }
        passes.push_back(p);
    }
    const auto& s = info.settings;
    return {{"hdri", info.hdriPath},
            {"renderer", info.glRenderer},
            {"source",
             {{"width", info.load.fileWidth}, {"height", info.load.fileHeight}, {"channels", info.load.fileChannels},
              {"downsampleFactor", info.load.downsampleFactor}, {"nanTexels", info.load.nanCount},
              {"infTexels", info.load.infCount}, {"negativeTexels", info.load.negativeCount},
              {"maxValue", info.load.maxValue}, {"notes", info.load.notes}}},
            {"settings",
             {{"cubeSize", s.cubeSize}, {"prefilterSize", s.prefilterSize}, {"prefilterLevels", s.resolvedPrefilterLevels()},
              {"prefilterSamples", s.prefilterSamples}, {"irradianceSize", s.irradianceSize},
              {"irradianceMethod", methodName(s.irradianceMethod)}, {"irradianceSourceSize", s.irradianceSourceSize}}},
            {"passes", passes}};
}

std::string writeBakeOutput(IblBaker& baker, const EnvironmentMaps& maps, const std::vector<PassReport>& reports,
                            const BakeOutputInfo& info, const std::string& folder)
{
    std::error_code ec;
    fs::create_directories(folder, ec);
    if (ec)
        return folder + ": cannot create folder: " + ec.message();
    const fs::path dir(folder);

    // Irradiance is smooth: 128 x 64 lat-long holds it exactly enough (bilinear from a 32^2 cube).
    HdrImage irradiance = baker.cubeToLatLong(maps.irradiance.id(), 0, 128, 64);
    if (auto e = writeExr((dir / "irradiance.exr").string(), irradiance.width, irradiance.height,
                          flatten(irradiance).data(), false, {{"lookbench:map", "irradiance E/pi"}});
        !e.empty())
        return e;
    for (int m = 0; m < maps.prefilterLevels; ++m) {
        const int face = std::max(1, maps.prefilterSize >> m);
        const double roughness = maps.prefilterLevels > 1 ? double(m) / (maps.prefilterLevels - 1) : 0.0;
        HdrImage level = baker.cubeToLatLong(maps.prefiltered.id(), m, std::max(8, 4 * face), std::max(4, 2 * face));
        if (auto e = writeExr((dir / ("prefilter_" + std::to_string(m) + ".exr")).string(), level.width, level.height,
                              flatten(level).data(), false,
                              {{"lookbench:roughness", roundTripString(roughness)}, {"lookbench:mip", std::to_string(m)}});
            !e.empty())
            return e;
    }
    int size = 0;
    const std::vector<float>& table = BrdfLut::table(&size);
    std::vector<float> lut(size_t(size) * size * 3);
    for (int row = 0; row < size; ++row) {
        const int y = size - 1 - row; // file rows from the top: the top row is the roughest
        for (int x = 0; x < size; ++x) {
            const size_t src = (size_t(y) * size + x) * 2, dst = (size_t(row) * size + x) * 3;
            lut[dst] = table[src];
            lut[dst + 1] = table[src + 1];
            lut[dst + 2] = 0.0f;
        }
    }
    if (auto e = writeExr((dir / "brdf_lut.exr").string(), size, size, lut.data(), false,
                          {{"lookbench:map", "brdf_lut R=scale G=bias; x: NdotV, rows from top: roughness 1 -> 0"}});
        !e.empty())
        return e;
    return writeFileAtomically(dir / "report.json", bakeReportJson(reports, info).dump(2) + "\n");
}

} // namespace lookbench
