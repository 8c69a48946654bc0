#include "support/test_support.h"

#include <QProcess>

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

void writeTextFile(const std::string& path, const std::string& text)
{
    std::error_code ec;
    std::filesystem::create_directories(std::filesystem::path(path).parent_path(), ec);
    std::ofstream(path, std::ios::binary) << text;
}

std::string resourcePath(const std::string& relative)
{
    return std::string(LOOKBENCH_SOURCE_RESOURCES) + "/" + relative;
}

std::string testDataPath(const std::string& relative)
{
    return std::string(LOOKBENCH_TEST_DATA) + "/" + relative;
}

} // namespace lookbench::test
