#pragma once
// Shared helpers of the test executables.

#include "gl/headless_context.h"

#include <glm/glm.hpp>

#include <QString>
#include <QStringList>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace lookbench::test {

// A current headless GL 4.5 context; aborts the test binary with the reason when none can be made
// (every machine that runs the suite has Mesa llvmpipe through EGL, so this is a real failure).
std::unique_ptr<HeadlessContext> requireContext();

struct ProcessResult {
    int exitCode = -1;
    QString out;
    QString err;
};
// Runs the built `lookbench` binary with `args` (no display server), waiting up to `timeoutMs`.
ProcessResult runLookbench(const QStringList& args, int timeoutMs = 300000);

// A fresh temporary directory for one test, removed when the returned object dies.
class TempDir {
public:
    TempDir();
    ~TempDir();
    const std::string& path() const { return m_path; }
    std::string file(const std::string& name) const { return m_path + "/" + name; }

private:
    std::string m_path;
};

// A whole file as bytes ("" if it cannot be read), and a text file written whole (its folder
// created; false when it could not be written).
std::string readFileBytes(const std::string& path);
bool writeTextFile(const std::string& path, const std::string& text);

// An image file's pixels as OpenImageIO reads them, interleaved, rows from the top; width 0 when the
// file cannot be opened or read.
template <typename T>
struct ImageFile {
    int width = 0, height = 0, channels = 0;
    std::vector<T> px;
    T at(int x, int y, int c) const { return px[(size_t(y) * size_t(width) + size_t(x)) * size_t(channels) + size_t(c)]; }
};
ImageFile<float> readImageFloat(const std::string& path);        // 8/16-bit files as 0..1
ImageFile<std::uint8_t> readImageBytes(const std::string& path); // 8-bit code values

// Writes `pixels` (interleaved floats, rows from the top) as an image file stored as `storedType`
// (an OpenImageIO TypeDesc::BASETYPE: UINT8, HALF, FLOAT...), the format chosen by the extension. A
// fourth (or second) channel is straight alpha. Returns false when it cannot be written.
bool writeImageFile(const std::string& path, int width, int height, int channels, int storedType,
                    const std::vector<float>& pixels);

// Whether every component of `a` is within `tolerance` of `b`.
bool near(float a, float b, float tolerance = 1e-6f);
bool near(const glm::vec3& a, const glm::vec3& b, float tolerance = 1e-6f);
// Within tolerance * max(1, |b|) per component: absolute below 1, relative above (HDR values).
bool nearScaled(const glm::vec3& a, const glm::vec3& b, float tolerance);
// "0.5, 0.25, 1": a vector in a failure message.
QByteArray str(const glm::vec3& v);

// The source tree's resources/ and tests/data folders.
std::string resourcePath(const std::string& relative);
std::string testDataPath(const std::string& relative);
// The JSON file of built-in preset `id` ("gold", "bricks"...); "" when there is none.
std::string builtInPresetJson(const std::string& id);

} // namespace lookbench::test
