// Build-time generator of the built-in preset library: for every resources/presets/<name>.json it
// writes <out>/<name>/<name>.json (a copy) and, when a generator of that name exists, the texture set
// the JSON refers to (albedo.png, orm.png, normal.png, height.png). The copied JSON is then loaded
// back, so a preset naming a texture that was not generated fails the build instead of the editor.
//
//   lookbench_generate_textures --presets DIR --out DIR [--size N] [--stamp FILE]

#include "core/atomic_file.h"
#include "material/material_json.h"
#include "material/procedural/preset_generators.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace fs = std::filesystem;
using namespace lookbench;

namespace {

int usage(const char* message)
{
    std::fprintf(stderr, "lookbench_generate_textures: %s\n"
                         "usage: lookbench_generate_textures --presets DIR --out DIR [--size N] [--stamp FILE]\n",
                 message);
    return 1;
}

std::string readAll(const fs::path& p)
{
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

// Generates one preset; returns "" or the error.
std::string generateOne(const fs::path& json, const fs::path& outRoot, int size)
{
    const std::string name = json.stem().string();
    const fs::path folder = outRoot / name;
    std::error_code ec;
    fs::create_directories(folder, ec);
    if (ec)
        return folder.string() + ": cannot create folder: " + ec.message();
    if (auto set = procedural::generatePresetTextures(name, size)) {
        if (std::string error = procedural::writeTextureSet(*set, folder); !error.empty())
            return error;
    }
    const fs::path copy = folder / json.filename();
    if (std::string error = writeFileAtomically(copy, readAll(json)); !error.empty())
        return error;
    std::string error;
    const auto doc = loadMaterial(copy, &error);
    if (!doc)
        return error;
    for (const auto& missing : doc->missingTextures)
        return json.string() + ": textures." + textureSlotName(missing.slot) + ": no generator wrote " +
               missing.path;
    return {};
}

} // namespace

int main(int argc, char** argv)
{
    fs::path presets, out, stamp;
    int size = 512;
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        if (i + 1 >= argc)
            return usage(("missing value after " + arg).c_str());
        if (arg == "--presets")
            presets = argv[++i];
        else if (arg == "--out")
            out = argv[++i];
        else if (arg == "--stamp")
            stamp = argv[++i];
        else if (arg == "--size") {
            size = std::atoi(argv[++i]);
            if (size < 16 || size > 4096 || (size & (size - 1)) != 0)
                return usage("--size must be a power of two in [16, 4096]");
        } else
            return usage(("unknown option " + arg).c_str());
    }
    if (presets.empty() || out.empty())
        return usage("--presets and --out are required");

    std::vector<fs::path> files;
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(presets, ec))
        if (entry.path().extension() == ".json")
            files.push_back(entry.path());
    if (ec)
        return usage((presets.string() + ": " + ec.message()).c_str());
    std::sort(files.begin(), files.end());

    const auto start = std::chrono::steady_clock::now();
    // Presets are independent: spread them over the cores (the build machine may have only two).
    std::atomic<size_t> next{0};
    std::mutex errorsMutex;
    std::vector<std::string> errors;
    const unsigned workers = std::max(1u, std::min(std::thread::hardware_concurrency(), unsigned(files.size())));
    std::vector<std::thread> threads;
    for (unsigned w = 0; w < workers; ++w)
        threads.emplace_back([&] {
            for (size_t i = next++; i < files.size(); i = next++)
                if (std::string error = generateOne(files[i], out, size); !error.empty()) {
                    std::lock_guard lock(errorsMutex);
                    errors.push_back(error);
                }
        });
    for (auto& t : threads)
        t.join();
    for (const auto& e : errors)
        std::fprintf(stderr, "lookbench_generate_textures: %s\n", e.c_str());
    if (!errors.empty())
        return 1;
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    std::printf("generated %zu presets at %dx%d in %.0f ms\n", files.size(), size, size, ms);
    if (!stamp.empty())
        if (std::string error = writeFileAtomically(stamp, std::to_string(files.size()) + " presets\n"); !error.empty()) {
            std::fprintf(stderr, "lookbench_generate_textures: %s\n", error.c_str());
            return 1;
        }
    return 0;
}
