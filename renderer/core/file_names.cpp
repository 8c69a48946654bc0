#include "core/file_names.h"

#include <algorithm>
#include <cctype>

namespace lookbench {

namespace {
// Where the extension starts in the file name, or npos.
size_t extensionStart(const std::string& name)
{
    if (name == "." || name == "..")
        return std::string::npos;
    return name.rfind('.');
}
} // namespace

std::string lowerExtension(const std::filesystem::path& path)
{
    const std::string name = path.filename().string();
    const size_t dot = extensionStart(name);
    if (dot == std::string::npos || dot + 1 == name.size())
        return {};
    std::string ext = name.substr(dot);
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return ext;
}

std::string nameWithoutExtension(const std::filesystem::path& path)
{
    const std::string name = path.filename().string();
    const size_t dot = extensionStart(name);
    if (dot == std::string::npos || dot + 1 == name.size())
        return name;
    return name.substr(0, dot);
}

} // namespace lookbench
