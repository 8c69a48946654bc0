#include "ibl/bake_output.h"

#include "core/atomic_file.h"
#include "core/interrupt_cleanup.h"
#include "ibl/brdf_lut.h"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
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

// Issue 22: what the maps lack when the sun was split off (a directional light to add back).
nlohmann::json sunJson(const BakeOutputInfo& info)
{
    if (!info.settings.splitSun)
        return {{"split", false}};
    const SunLight& sun = info.sun;
    nlohmann::json j = {{"split", sun.present}, {"description", info.sunDescription}};
    if (sun.present) {
        j["direction"] = {sun.direction.x, sun.direction.y, sun.direction.z};
        j["angularRadiusDegrees"] = double(sun.angularRadius) * 180.0 / 3.14159265358979323846;
        j["irradiance"] = {sun.irradiance.r, sun.irradiance.g, sun.irradiance.b};
    }
    return j;
}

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
            {"passes", passes},
            {"sun", sunJson(info)}};
}

namespace {

// A name a bake writes, or the temporary file of an interrupted one.
bool isBakeFileName(const std::string& name)
{
    if (name == "irradiance.exr" || name == "brdf_lut.exr" || name == "report.json")
        return true;
    if (name.rfind("prefilter_", 0) == 0 && name.size() > 14 && name.compare(name.size() - 4, 4, ".exr") == 0)
        return name.find_first_not_of("0123456789", 10) == name.size() - 4;
    return name.size() > 1 && name[0] == '.' && name.find(".tmp-") != std::string::npos;
}

// The entries of `folder` that a bake does not write.
std::vector<std::string> foreignEntries(const fs::path& folder)
{
    std::vector<std::string> out;
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(folder, ec)) {
        const std::string name = entry.path().filename().string();
        if (!entry.is_regular_file(ec) || !isBakeFileName(name))
            out.push_back(name);
    }
    std::sort(out.begin(), out.end());
    return out;
}

std::string writeMaps(IblBaker& baker, const EnvironmentMaps& maps, const std::vector<PassReport>& reports,
                      const BakeOutputInfo& info, const fs::path& dir);

// `error` with the staging folder's path replaced by the target's, so messages name what the user asked for.
std::string renamedError(std::string error, const fs::path& staging, const fs::path& target)
{
    const std::string from = staging.string(), to = target.string();
    for (size_t at = error.find(from); at != std::string::npos; at = error.find(from, at + to.size()))
        error.replace(at, from.size(), to);
    return error;
}

// Moves the files of `staging` into the existing `target`, then removes bake files there that this
// bake did not write (the --force case, where other files stay).
std::string mergeInto(const fs::path& staging, const fs::path& target)
{
    std::vector<std::string> written;
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(staging, ec))
        written.push_back(entry.path().filename().string());
    for (const std::string& name : written)
        if (std::rename((staging / name).c_str(), (target / name).c_str()) != 0)
            return (target / name).string() + ": cannot move into place: " + std::strerror(errno);
    for (const auto& entry : fs::directory_iterator(target, ec)) {
        const std::string name = entry.path().filename().string();
        if (isBakeFileName(name) && std::find(written.begin(), written.end(), name) == written.end())
            fs::remove(entry.path(), ec);
    }
    return {};
}

} // namespace

std::string checkBakeFolder(const std::string& folder, bool force)
{
    if (folder.empty())
        return "--out: no folder name given";
    if (folder.find('\0') != std::string::npos)
        return "--out: the folder name contains a NUL character";
    std::error_code ec;
    const fs::file_status status = fs::status(folder, ec);
    if (!fs::exists(status))
        return {};
    if (!fs::is_directory(status))
        return folder + ": is a file, not a folder";
    const std::vector<std::string> foreign = foreignEntries(folder);
    if (foreign.empty() || force)
        return {};
    std::string names;
    for (size_t i = 0; i < foreign.size() && i < 3; ++i)
        names += (i ? ", " : "") + foreign[i];
    if (foreign.size() > 3)
        names += " and " + std::to_string(foreign.size() - 3) + " more";
    return folder + ": holds files a bake does not write (" + names +
           "); choose an empty folder, or pass --force to write the bake beside them";
}

std::string writeBakeOutput(IblBaker& baker, const EnvironmentMaps& maps, const std::vector<PassReport>& reports,
                            const BakeOutputInfo& info, const std::string& folder, bool force)
{
    if (std::string why = checkBakeFolder(folder, force); !why.empty())
        return why;
    std::error_code ec;
    const fs::path target = fs::absolute(fs::path(folder), ec).lexically_normal();
    if (ec)
        return folder + ": cannot resolve the path: " + ec.message();
    const fs::path parent = target.has_filename() ? target.parent_path() : target.parent_path().parent_path();
    const fs::path finalTarget = target.has_filename() ? target : target.parent_path();
    if (finalTarget.filename().native().size() > kMaxFileNameBytes)
        return folder + ": the folder name is longer than " + std::to_string(kMaxFileNameBytes) + " bytes";
    fs::create_directories(parent, ec);
    if (ec)
        return parent.string() + ": cannot create folder: " + ec.message();

    // Beside the target, on the same file system, so moving it into place is a rename.
    const fs::path staging = temporaryPathFor(finalTarget);
    const CleanupOnInterrupt cleanup(staging);
    fs::create_directory(staging, ec);
    if (ec)
        return parent.string() + ": cannot create a folder to bake into: " + ec.message();
    const auto abandon = [&](const std::string& error) {
        fs::remove_all(staging, ec);
        return renamedError(error, staging, finalTarget);
    };
    if (std::string e = writeMaps(baker, maps, reports, info, staging); !e.empty())
        return abandon(e);

    if (!fs::exists(finalTarget, ec)) {
        if (std::rename(staging.c_str(), finalTarget.c_str()) != 0)
            return abandon(finalTarget.string() + ": cannot move the bake into place: " + std::strerror(errno));
        return {};
    }
    if (!foreignEntries(finalTarget).empty()) // only with force
        return abandon(mergeInto(staging, finalTarget));
    // Swap the two folders in one step; the old set then goes with the staging folder.
    if (::renameat2(AT_FDCWD, staging.c_str(), AT_FDCWD, finalTarget.c_str(), RENAME_EXCHANGE) != 0) {
        // File systems without RENAME_EXCHANGE: the old set is set aside for the moment of the swap.
        const fs::path old = temporaryPathFor(finalTarget);
        const CleanupOnInterrupt cleanupOld(old);
        if (std::rename(finalTarget.c_str(), old.c_str()) != 0)
            return abandon(finalTarget.string() + ": cannot replace the earlier bake: " + std::strerror(errno));
        if (std::rename(staging.c_str(), finalTarget.c_str()) != 0) {
            const std::string why = std::strerror(errno);
            std::rename(old.c_str(), finalTarget.c_str());
            return abandon(finalTarget.string() + ": cannot move the bake into place: " + why);
        }
        fs::remove_all(old, ec);
        return {};
    }
    fs::remove_all(staging, ec); // now the earlier bake
    return {};
}

namespace {

std::string writeMaps(IblBaker& baker, const EnvironmentMaps& maps, const std::vector<PassReport>& reports,
                      const BakeOutputInfo& info, const fs::path& dir)
{
    // Irradiance is smooth: 128 x 64 lat-long holds it exactly enough (bilinear from a 32^2 cube).
    HdrImage irradiance = baker.cubeToLatLong(maps.irradiance.id(), 0, 128, 64);
    if (auto e = writeExr((dir / "irradiance.exr").string(), irradiance.width, irradiance.height,
                          flatten(irradiance).data(), false, {{"lookbench:map", "irradiance E/pi"}});
        !e.empty())
        return e;
    for (int m = 0; m < maps.prefilterLevels; ++m) {
        const int face = std::max(1, maps.prefilterSize >> m);
        const double roughness = maps.prefilterLevels > 1 ? double(m) / (maps.prefilterLevels - 1) : 0.0;
        HdrImage level = baker.prefilterToLatLong(maps, info.settings, m, std::max(8, 4 * face), std::max(4, 2 * face));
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

} // namespace

} // namespace lookbench
