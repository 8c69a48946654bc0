#include "core/atomic_file.h"

#include "core/file_names.h"
#include "core/interrupt_cleanup.h"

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
    const std::string tag = ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
    const std::string name = path.filename().string();
    std::string stem = nameWithoutExtension(path);
    std::string extension = name.substr(stem.size()); // as typed: writers pick the format by it
    if (extension.size() > 16) {
        stem = name;
        extension.clear();
    }
    // Within NAME_MAX: the stem gives way, cut at a UTF-8 character boundary.
    const size_t room = kMaxFileNameBytes - 1 - tag.size() - extension.size();
    if (stem.size() > room) {
        size_t cut = room;
        while (cut > 0 && (static_cast<unsigned char>(stem[cut]) & 0xC0) == 0x80)
            --cut;
        stem.resize(cut);
    }
    return path.parent_path() / ("." + stem + tag + extension);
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

std::string checkOutputFile(const fs::path& path)
{
    if (path.empty() || !path.has_filename())
        return "no file name given";
    if (path.native().find('\0') != std::string::npos)
        return "the file name contains a NUL character";
    if (path.filename().native().size() > kMaxFileNameBytes)
        return "the file name is longer than " + std::to_string(kMaxFileNameBytes) + " bytes";
    std::error_code ec;
    if (fs::is_directory(path, ec))
        return "is a folder, not a file";
    const fs::path folder = fs::absolute(path, ec).parent_path();
    if (ec)
        return "cannot resolve the path: " + ec.message();
    if (!fs::is_directory(folder, ec))
        return fs::exists(folder, ec) ? "its folder " + folder.string() + " is not a folder"
                                      : "the folder " + folder.string() + " does not exist";
    return {};
}

std::string replaceFileAtomically(const fs::path& path, const std::function<std::string(const fs::path&)>& write)
{
    if (std::string why = checkOutputFile(path); !why.empty())
        return path.string() + ": " + why;
    std::error_code ec;
    const fs::path temp = temporaryPathFor(path);
    const CleanupOnInterrupt cleanup(temp);
    std::string error = write(temp);
    if (error.empty())
        error = syncFile(temp);
    if (error.empty() && std::rename(temp.c_str(), path.c_str()) != 0)
        error = std::string("cannot rename temporary file: ") + std::strerror(errno);
    if (!error.empty()) {
        fs::remove(temp, ec);
        // Writers name the file they were given; the user asked for `path`, not its temporary twin.
        const std::string asked = path.filename().string();
        for (const std::string& name : {temp.string(), temp.filename().string()})
            for (size_t at = error.find(name); at != std::string::npos; at = error.find(name, at + asked.size()))
                error.replace(at, name.size(), asked);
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
