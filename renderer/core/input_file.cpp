#include "core/input_file.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace lookbench {
namespace fs = std::filesystem;

namespace {
constexpr std::uintmax_t kMiB = 1024ull * 1024ull;
constexpr std::uintmax_t kGiB = 1024ull * kMiB;

std::string checkStat(const struct stat& st, InputKind kind)
{
    if (S_ISDIR(st.st_mode))
        return "is a folder, not a file";
    if (!S_ISREG(st.st_mode))
        return "is not a regular file (a FIFO, device or socket)";
    if (std::uintmax_t(st.st_size) > maxInputBytes(kind))
        return "is " + formatBytes(std::uintmax_t(st.st_size)) + ", more than the " +
               formatBytes(maxInputBytes(kind)) + " limit for " + inputNoun(kind);
    return {};
}
} // namespace

std::uintmax_t maxInputBytes(InputKind kind)
{
    switch (kind) {
    case InputKind::MaterialJson:
    case InputKind::LookFile:
    case InputKind::OcioConfig:
        return 64 * kMiB; // hand-written text; real ones are a few KiB
    case InputKind::Hdri:
    case InputKind::Image:
    case InputKind::Archive:
        return 4 * kGiB;
    case InputKind::Texture:
    case InputKind::ColourLut:
        return 1 * kGiB;
    case InputKind::Model:
        return 2 * kGiB;
    }
    return 0;
}

const char* inputNoun(InputKind kind)
{
    switch (kind) {
    case InputKind::MaterialJson: return "a material file";
    case InputKind::LookFile: return "a look file";
    case InputKind::Hdri: return "an HDRI";
    case InputKind::Image: return "an image";
    case InputKind::Texture: return "a texture";
    case InputKind::Model: return "a glTF model";
    case InputKind::OcioConfig: return "an OCIO config";
    case InputKind::Archive: return "a material archive";
    case InputKind::ColourLut: return "a colour LUT";
    }
    return "a file";
}

std::string formatBytes(std::uintmax_t bytes)
{
    if (bytes < kMiB)
        return std::to_string(bytes) + " bytes";
    const bool gib = bytes >= kGiB;
    const double value = double(bytes) / double(gib ? kGiB : kMiB);
    char text[32];
    if (value == std::floor(value))
        std::snprintf(text, sizeof text, "%.0f %s", value, gib ? "GiB" : "MiB");
    else
        std::snprintf(text, sizeof text, "%.1f %s", value, gib ? "GiB" : "MiB");
    return text;
}

std::string checkInputFile(const fs::path& path, InputKind kind)
{
    if (path.empty())
        return "no file name given";
    if (path.native().find('\0') != std::string::npos)
        return "the file name contains a NUL character";
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0)
        return errno == ENOENT || errno == ENOTDIR ? std::string("file not found")
                                                   : std::string("cannot read it (") + std::strerror(errno) + ")";
    return checkStat(st, kind);
}

namespace {
template <typename Bytes>
std::string readInto(const fs::path& path, InputKind kind, Bytes& bytes)
{
    bytes.clear();
    if (std::string why = checkInputFile(path, kind); !why.empty())
        return why;
    const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0)
        return std::string("cannot open it (") + std::strerror(errno) + ")";
    struct stat st {};
    std::string why = ::fstat(fd, &st) != 0 ? std::string("cannot read it (") + std::strerror(errno) + ")"
                                            : checkStat(st, kind);
    if (why.empty()) {
        const std::uintmax_t limit = maxInputBytes(kind);
        bytes.reserve(size_t(st.st_size));
        char chunk[1 << 16];
        for (;;) {
            const ssize_t n = ::read(fd, chunk, sizeof chunk);
            if (n < 0 && errno == EINTR)
                continue;
            if (n < 0) {
                why = std::string("cannot read it (") + std::strerror(errno) + ")";
                break;
            }
            if (n == 0)
                break;
            if (bytes.size() + size_t(n) > limit) {
                why = "grew past the " + formatBytes(limit) + " limit for " + inputNoun(kind) + " while being read";
                break;
            }
            bytes.insert(bytes.end(), chunk, chunk + n);
        }
    }
    ::close(fd);
    if (!why.empty())
        bytes.clear();
    return why;
}
} // namespace

std::string readInputFile(const fs::path& path, InputKind kind, std::string& bytes)
{
    return readInto(path, kind, bytes);
}

std::string readInputFile(const fs::path& path, InputKind kind, std::vector<unsigned char>& bytes)
{
    return readInto(path, kind, bytes);
}

} // namespace lookbench
