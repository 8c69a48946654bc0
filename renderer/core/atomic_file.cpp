#include "core/atomic_file.h"

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <unistd.h>

namespace lookbench {
namespace fs = std::filesystem;

fs::path temporaryPathFor(const fs::path& path)
{
    static std::atomic<unsigned> counter{0};
    const std::string name = "." + path.stem().string() + ".tmp-" + std::to_string(::getpid()) + "-" +
                             std::to_string(counter++) + path.extension().string();
    return path.parent_path() / name;
}

namespace {
std::string syncFile(const fs::path& path)
{
    const int fd = ::open(path.c_str(), O_RDONLY);
    if (fd < 0)
        return std::strerror(errno);
    const int rc = ::fsync(fd);
    ::close(fd);
    return rc == 0 ? std::string() : std::string(std::strerror(errno));
}
} // namespace

std::string replaceFileAtomically(const fs::path& path, const std::function<std::string(const fs::path&)>& write)
{
    const fs::path temp = temporaryPathFor(path);
    std::string error = write(temp);
    if (error.empty())
        error = syncFile(temp);
    if (error.empty() && std::rename(temp.c_str(), path.c_str()) != 0)
        error = std::string("cannot rename temporary file: ") + std::strerror(errno);
    if (!error.empty()) {
        std::error_code ec;
        fs::remove(temp, ec);
        return path.string() + ": " + error;
    }
    return {};
}

std::string writeFileAtomically(const fs::path& path, std::string_view bytes)
{
    return replaceFileAtomically(path, [&](const fs::path& temp) -> std::string {
        std::FILE* f = std::fopen(temp.c_str(), "wb");
        if (!f)
            return std::string("cannot create file: ") + std::strerror(errno);
        const size_t written = std::fwrite(bytes.data(), 1, bytes.size(), f);
        const bool ok = written == bytes.size() && std::fflush(f) == 0;
        const int savedErrno = errno;
        std::fclose(f);
        return ok ? std::string() : std::string("write failed: ") + std::strerror(savedErrno);
    });
}

} // namespace lookbench
