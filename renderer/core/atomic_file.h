#pragma once
// Atomic file replacement: content goes to a temporary file in the same folder, is flushed to disk,
// then renamed over the target, so a crash leaves either the old file or the new one, never half.

#include <filesystem>
#include <functional>
#include <string>
#include <string_view>

namespace lookbench {

// Whether `path` can be written as a file: "" or the reason, without the path: "no file name given",
// "the file name is longer than 255 bytes", "is a folder, not a file", "the folder X does not exist".
// Commands check their outputs with it before the work, and every atomic write does again.
std::string checkOutputFile(const std::filesystem::path& path);

// Writes `bytes` to `path` atomically. Returns "" or "<path>: <reason>".
std::string writeFileAtomically(const std::filesystem::path& path, std::string_view bytes);

// For writers that need a file name (OpenImageIO): calls write(tempPath), which returns "" or an error;
// on success fsyncs and renames tempPath over `path`, else removes tempPath.
std::string replaceFileAtomically(const std::filesystem::path& path,
                                  const std::function<std::string(const std::filesystem::path& tempPath)>& write);

// Longest file name the file systems we write to accept (NAME_MAX on Linux).
constexpr size_t kMaxFileNameBytes = 255;

// The temporary name used beside `path` (".<name>.tmp-<pid>-<n><ext>", keeping the extension so
// format-sniffing writers still work, the name shortened to stay within kMaxFileNameBytes). It is
// removed if the process is interrupted (core/interrupt_cleanup.h). Exposed for the tests.
std::filesystem::path temporaryPathFor(const std::filesystem::path& path);

} // namespace lookbench
