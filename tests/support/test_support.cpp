#include "support/test_support.h"

#include "material/preset_library.h"

#include <OpenImageIO/imageio.h>

#include <QProcess>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace lookbench::test {

std::unique_ptr<HeadlessContext> requireContext()
{
    std::string error;
    auto context = HeadlessContext::create(&error);
    if (!context) {
        std::fprintf(stderr, "FATAL: %s\n", error.c_str());
        std::abort();
    }
    return context;
}

ProcessResult runLookbench(const QStringList& args, int timeoutMs)
{
    QProcess process;
    process.start(QStringLiteral(LOOKBENCH_BINARY), args);
    ProcessResult result;
    if (!process.waitForFinished(timeoutMs)) {
        process.kill();
        process.waitForFinished();
        result.err = "timed out";
        return result;
    }
    result.exitCode = process.exitStatus() == QProcess::NormalExit ? process.exitCode() : -1;
    result.out = QString::fromUtf8(process.readAllStandardOutput());
    result.err = QString::fromUtf8(process.readAllStandardError());
    return result;
}

TempDir::TempDir()
{
    std::string pattern = (std::filesystem::temp_directory_path() / "lookbench-test-XXXXXX").string();
    if (!mkdtemp(pattern.data()))
        std::abort();
    m_path = pattern;
}

TempDir::~TempDir()
{
    std::error_code ec;
    std::filesystem::remove_all(m_path, ec);
}

std::string readFileBytes(const std::string& path)
{
    std::ifstream in(path, std::ios::binary);
    std::ostringstream bytes;
    bytes << in.rdbuf();
    return bytes.str();
}

bool writeTextFile(const std::string& path, const std::string& text)
{
    std::error_code ec;
    std::filesystem::create_directories(std::filesystem::path(path).parent_path(), ec);
    std::ofstream out(path, std::ios::binary);
    out << text;
    out.close();
    return bool(out);
}

std::string resourcePath(const std::string& relative)
{
    return std::string(LOOKBENCH_SOURCE_RESOURCES) + "/" + relative;
}

std::string testDataPath(const std::string& relative)
{
    return std::string(LOOKBENCH_TEST_DATA) + "/" + relative;
}

std::string builtInPresetJson(const std::string& id)
{
    std::string error;
    for (const PresetEntry& e : builtInPresets(&error))
        if (e.id == id)
            return e.jsonPath.string();
    return {};
}

namespace {
template <typename T>
ImageFile<T> readImageAs(const std::string& path, OIIO::TypeDesc type)
{
    ImageFile<T> img;
    auto in = OIIO::ImageInput::open(path);
    if (!in)
        return img;
    const OIIO::ImageSpec& spec = in->spec();
    std::vector<T> px(size_t(spec.width) * size_t(spec.height) * size_t(spec.nchannels));
    if (!in->read_image(0, 0, 0, spec.nchannels, type, px.data()))
        return img;
    img.width = spec.width;
    img.height = spec.height;
    img.channels = spec.nchannels;
    img.px = std::move(px);
    return img;
}
} // namespace

bool near(float a, float b, float tolerance)
{
    return std::abs(a - b) <= tolerance;
}

bool near(const glm::vec3& a, const glm::vec3& b, float tolerance)
{
    return glm::all(glm::lessThanEqual(glm::abs(a - b), glm::vec3(tolerance)));
}

bool nearScaled(const glm::vec3& a, const glm::vec3& b, float tolerance)
{
    return glm::all(glm::lessThanEqual(glm::abs(a - b), glm::vec3(tolerance) * glm::max(glm::vec3(1.0f), glm::abs(b))));
}

QByteArray str(const glm::vec3& v)
{
    return QByteArray::number(v.x) + ", " + QByteArray::number(v.y) + ", " + QByteArray::number(v.z);
}

ImageFile<float> readImageFloat(const std::string& path) { return readImageAs<float>(path, OIIO::TypeDesc::FLOAT); }

bool writeImageFile(const std::string& path, int width, int height, int channels, int storedType,
                    const std::vector<float>& pixels)
{
    auto out = OIIO::ImageOutput::create(path);
    OIIO::ImageSpec spec(width, height, channels, OIIO::TypeDesc(OIIO::TypeDesc::BASETYPE(storedType)));
    if (channels == 2 || channels == 4)
        spec.alpha_channel = channels - 1;
    spec.attribute("oiio:UnassociatedAlpha", 1); // write the values as given
    return out && out->open(path, spec) && out->write_image(OIIO::TypeDesc::FLOAT, pixels.data()) && out->close();
}
ImageFile<std::uint8_t> readImageBytes(const std::string& path)
{
    return readImageAs<std::uint8_t>(path, OIIO::TypeDesc::UINT8);
}

} // namespace lookbench::test
