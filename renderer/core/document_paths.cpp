#include "core/document_paths.h"

namespace lookbench {
namespace fs = std::filesystem;

std::string resolveDocumentPath(const std::string& path, const fs::path& folder)
{
    if (path.empty())
        return {};
    const fs::path p(path);
    return (p.is_absolute() ? p : fs::absolute(folder) / p).lexically_normal().string();
}

std::string portablePath(const std::string& path, const fs::path& folder)
{
    if (path.empty() || !fs::path(path).is_absolute())
        return path;
    const fs::path relative = fs::path(path).lexically_relative(folder);
    if (relative.empty())
        return path;
    size_t up = 0, depth = 0;
    for (const auto& part : relative)
        up += part == "..";
    for (const auto& part : folder.relative_path())
        depth += !part.empty();
    return up >= depth && depth > 0 ? path : relative.generic_string();
}

std::string pathInsideOrAbsolute(const std::string& path, const fs::path& folder)
{
    if (path.empty() || !fs::path(path).is_absolute())
        return path;
    const fs::path relative = fs::path(path).lexically_normal().lexically_relative(folder);
    if (relative.empty() || relative == ".")
        return path;
    for (const auto& part : relative)
        if (part == "..")
            return path;
    return relative.generic_string();
}

} // namespace lookbench
