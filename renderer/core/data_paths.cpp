#include "core/data_paths.h"

#include <cstdlib>
#include <stdexcept>
#include <system_error>
#include <vector>

namespace lookbench {
namespace fs = std::filesystem;

fs::path executablePath()
{
    std::error_code ec;
    return fs::read_symlink("/proc/self/exe", ec);
}

namespace {
std::vector<fs::path> candidates()
{
    std::vector<fs::path> result;
    if (const char* env = std::getenv("LOOKBENCH_DATA_DIR"); env && *env)
        result.emplace_back(env);
    const fs::path exe = executablePath();
    if (!exe.empty())
        result.push_back(exe.parent_path().parent_path() / LOOKBENCH_INSTALL_DATADIR);
    // The package test sets LOOKBENCH_NO_SOURCE_FALLBACK=1 so an unpacked binary cannot silently
    // read the source tree's resources/ instead of its own share/lookbench.
    // The build tree's generated data (presets/<name>/ with their textures) is a build-tree fallback too.
    if (const char* off = std::getenv("LOOKBENCH_NO_SOURCE_FALLBACK"); !off || std::string(off) != "1") {
#ifdef LOOKBENCH_BUILD_DATA
        result.emplace_back(LOOKBENCH_BUILD_DATA);
#endif
        result.emplace_back(LOOKBENCH_SOURCE_RESOURCES);
    }
    return result;
}
} // namespace

fs::path dataDirectory()
{
    std::error_code ec;
    for (const auto& dir : candidates())
        if (fs::is_directory(dir / "hdri", ec))
            return dir;
    return {};
}

bool isInDataFolders(const fs::path& path)
{
    std::error_code ec;
    const fs::path file = fs::weakly_canonical(fs::absolute(path, ec), ec);
    if (ec)
        return false;
    for (const auto& candidate : candidates()) {
        const fs::path dir = fs::weakly_canonical(candidate, ec);
        if (ec || dir.empty() || !fs::is_directory(dir, ec))
            continue;
        auto d = dir.begin();
        auto f = file.begin();
        while (d != dir.end() && f != file.end() && *d == *f)
            ++d, ++f;
        if (d == dir.end())
            return true;
    }
    return false;
}

fs::path dataFile(const std::string& relative)
{
    std::error_code ec;
    std::string searched;
    for (const auto& dir : candidates()) {
        if (fs::exists(dir / relative, ec))
            return dir / relative;
        searched.append(" ").append(dir.string());
    }
    throw std::runtime_error("data file " + relative + " not found in:" + searched);
}

} // namespace lookbench
