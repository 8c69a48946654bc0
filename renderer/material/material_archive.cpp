#include "material/material_archive.h"

#include "core/input_file.h"

#include "core/atomic_file.h"

#include <zip.h>

#include <algorithm>
#include <fstream>
#include <memory>
#include <sstream>
#include <vector>

namespace lookbench {
namespace fs = std::filesystem;

namespace {

// An archive bigger than this is refused on import: a material with 4K maps is a few hundred MiB at
// most, and a "zip bomb" must not fill the disk.
constexpr zip_uint64_t kMaxArchiveBytes = zip_uint64_t(2) << 30;

struct ZipDiscard {
    void operator()(zip_t* z) const { zip_discard(z); }
};
using ZipHandle = std::unique_ptr<zip_t, ZipDiscard>;

struct ZipFileClose {
    void operator()(zip_file_t* f) const { zip_fclose(f); }
};

std::string zipOpenError(int code)
{
    zip_error_t error;
    zip_error_init_with_code(&error, code);
    std::string text = zip_error_strerror(&error);
    zip_error_fini(&error);
    return text;
}

bool readFile(const fs::path& path, std::string& out)
{
    std::ifstream in(path, std::ios::binary);
    if (!in)
        return false;
    std::ostringstream s;
    s << in.rdbuf();
    out = s.str();
    return bool(in) || in.eof();
}

// Where a slot's texture goes inside the archive: <textures folder>/<slot><ext of the source>.
std::string archiveTextureName(TextureSlot slot, const std::string& source, const std::string& texturesFolder)
{
    return texturesFolder + "/" + textureSlotName(slot) + fs::path(source).extension().string();
}

// The document as it will read inside the archive rooted at `root`, plus (archive name, source file)
// for every texture to copy. Fails on a missing texture.
struct ArchivePlan {
    std::string json;
    std::vector<std::pair<std::string, std::string>> files;
};

std::optional<ArchivePlan> planArchive(const MaterialDocument& document, const fs::path& root, const fs::path& target,
                                       std::string* error, const std::string& texturesFolder = "textures")
{
    MaterialDocument copy = document;
    ArchivePlan plan;
    for (const auto& missing : findMissingTextures(document.material)) {
        *error = target.string() + ": " + describeMissingTexture(missing);
        return std::nullopt;
    }
    for (size_t i = 0; i < kTextureSlotCount; ++i) {
        TextureRef& t = copy.material.textures[i];
        if (t.empty())
            continue;
        const std::string name = archiveTextureName(TextureSlot(i), t.path, texturesFolder);
        plan.files.emplace_back(name, t.path);
        t.path = (root / name).string();
    }
    plan.json = materialToJson(copy, root);
    return plan;
}

// An archive entry name that stays inside the destination folder: relative ("/etc/x" and "C:/x" are
// not), no "..", no backslash (which some tools read as a separator).
bool safeEntryName(const std::string& name)
{
    if (name.empty() || name.front() == '/' || name.find('\\') != std::string::npos)
        return false;
    if (name.size() >= 2 && name[1] == ':')
        return false;
    for (const auto& part : fs::path(name))
        if (part == "..")
            return false;
    return true;
}

// Why an entry is not a plain file or folder ("it is a symbolic link"), from the Unix mode a zip made
// on Unix keeps in its external attributes; "" for a file or folder. A link is never extracted: it
// could point anywhere, and a later entry written through it would land outside the destination.
std::string entryTypeProblem(zip_t* zip, zip_uint64_t index)
{
    zip_uint8_t system = 0;
    zip_uint32_t attributes = 0;
    if (zip_file_get_external_attributes(zip, index, 0, &system, &attributes) != 0 || system != ZIP_OPSYS_UNIX)
        return {};
    const zip_uint32_t type = (attributes >> 16) & 0170000;
    if (type == 0120000)
        return "it is a symbolic link";
    if (type != 0 && type != 0100000 && type != 0040000)
        return "it is not a plain file or folder";
    return {};
}

// What an import wrote, removed again when it fails half-way (a truncated entry): a refused archive
// leaves the destination as it found it.
class ExtractionUndo {
  public:
    // Call before creating `dir` and its parents: records the ones that do not exist yet. Files that
    // were there before are not recorded (they are overwritten, never removed).
    void creatingFolder(const fs::path& dir)
    {
        std::error_code ec;
        for (fs::path p = dir; !p.empty() && !fs::exists(p, ec); p = p.parent_path()) {
            m_folders.push_back(p);
            if (p == p.parent_path())
                break;
        }
    }
    void wroteFile(const fs::path& file) { m_files.push_back(file); }
    void keep() { m_files.clear(), m_folders.clear(); }
    ~ExtractionUndo()
    {
        std::error_code ec;
        for (const fs::path& f : m_files)
            fs::remove(f, ec);
        // Deepest first; a folder that holds anything not ours stays.
        std::sort(m_folders.begin(), m_folders.end(),
                  [](const fs::path& a, const fs::path& b) { return a.native().size() > b.native().size(); });
        for (const fs::path& d : m_folders)
            fs::remove(d, ec);
    }

  private:
    std::vector<fs::path> m_files, m_folders;
};

} // namespace

namespace {
// The document as <root>/<jsonName> with its textures in <root>/<texturesFolder>/; messages name `target`.
std::string writeMaterialWithTextures(const MaterialDocument& document, const fs::path& root, const std::string& jsonName,
                                      const std::string& texturesFolder, const fs::path& target)
{
    std::string error;
    const auto plan = planArchive(document, root, target, &error, texturesFolder);
    if (!plan)
        return error;
    std::error_code ec;
    fs::create_directories(root / texturesFolder, ec);
    if (ec)
        return target.string() + ": cannot create folder: " + ec.message();
    for (const auto& [name, source] : plan->files) {
        std::string bytes;
        if (!readFile(source, bytes))
            return source + ": cannot read the texture";
        if (std::string e = writeFileAtomically(root / name, bytes); !e.empty())
            return e;
    }
    return writeFileAtomically(root / jsonName, plan->json);
}
} // namespace

std::string exportMaterialFolder(const MaterialDocument& document, const fs::path& folder)
{
    return writeMaterialWithTextures(document, fs::absolute(folder).lexically_normal(), kArchiveMaterialFile,
                                     "textures", folder);
}

std::string exportMaterialWithTextures(const MaterialDocument& document, const fs::path& jsonPath,
                                       const std::string& texturesFolder)
{
    return writeMaterialWithTextures(document, fs::absolute(jsonPath).lexically_normal().parent_path(),
                                     jsonPath.filename().string(), texturesFolder, jsonPath);
}

std::string exportMaterialArchive(const MaterialDocument& document, const fs::path& zipPath)
{
    // A root that cannot clash with real files: paths inside are only ever written relative to it.
    const fs::path root = "/lookbench-archive-root";
    std::string error;
    const auto plan = planArchive(document, root, zipPath, &error);
    if (!plan)
        return error;
    return replaceFileAtomically(zipPath, [&](const fs::path& temp) -> std::string {
        int code = 0;
        ZipHandle zip(zip_open(temp.c_str(), ZIP_CREATE | ZIP_TRUNCATE, &code));
        if (!zip)
            return "cannot create archive: " + zipOpenError(code);
        // libzip reads the sources at zip_close(); keep the bytes alive until then.
        std::vector<std::string> contents;
        contents.reserve(plan->files.size() + 1);
        contents.push_back(plan->json);
        std::vector<std::string> names{kArchiveMaterialFile};
        for (const auto& [name, source] : plan->files) {
            contents.emplace_back();
            if (!readFile(source, contents.back()))
                return source + ": cannot read the texture";
            names.push_back(name);
        }
        for (size_t i = 0; i < names.size(); ++i) {
            zip_source_t* src = zip_source_buffer(zip.get(), contents[i].data(), contents[i].size(), 0);
            const zip_int64_t index = src ? zip_file_add(zip.get(), names[i].c_str(), src, ZIP_FL_ENC_UTF_8) : -1;
            if (index < 0) {
                if (src)
                    zip_source_free(src);
                return "cannot add " + names[i] + ": " + zip_strerror(zip.get());
            }
            if (i > 0)
                zip_set_file_compression(zip.get(), zip_uint64_t(index), ZIP_CM_STORE, 0);
        }
        if (zip_close(zip.get()) != 0)
            return std::string("cannot write archive: ") + zip_strerror(zip.get());
        zip.release(); // zip_close freed it
        return {};
    });
}

std::optional<MaterialDocument> importMaterialFolder(const fs::path& folder, std::string* error)
{
    return loadMaterial(folder / kArchiveMaterialFile, error);
}

std::optional<MaterialDocument> importMaterialArchive(const fs::path& zipPath, const fs::path& destination,
                                                      std::string* error)
{
    auto fail = [&](const std::string& reason) -> std::optional<MaterialDocument> {
        if (error)
            *error = zipPath.string() + ": " + reason;
        return std::nullopt;
    };
    std::error_code ec;
    if (std::string why = checkInputFile(zipPath, InputKind::Archive); !why.empty())
        return fail(why);
    int code = 0;
    ZipHandle zip(zip_open(zipPath.c_str(), ZIP_RDONLY | ZIP_CHECKCONS, &code));
    if (!zip)
        return fail("not a readable .zip archive: " + zipOpenError(code));

    // Check every entry before writing anything.
    const zip_int64_t count = zip_get_num_entries(zip.get(), 0);
    zip_uint64_t total = 0;
    bool hasMaterial = false;
    std::vector<std::pair<zip_uint64_t, std::string>> entries;
    for (zip_int64_t i = 0; i < count; ++i) {
        zip_stat_t st;
        if (zip_stat_index(zip.get(), zip_uint64_t(i), 0, &st) != 0 || !(st.valid & ZIP_STAT_NAME))
            return fail("entry " + std::to_string(i) + ": unreadable: " + zip_strerror(zip.get()));
        const std::string name = st.name;
        if (!safeEntryName(name))
            return fail("entry \"" + name + "\": refused, it would be written outside the destination folder");
        if (std::string why = entryTypeProblem(zip.get(), zip_uint64_t(i)); !why.empty())
            return fail("entry \"" + name + "\": refused, " + why);
        total += (st.valid & ZIP_STAT_SIZE) ? st.size : 0;
        if (total > kMaxArchiveBytes)
            return fail("refused: more than " + std::to_string(kMaxArchiveBytes >> 30) + " GiB uncompressed");
        hasMaterial = hasMaterial || name == kArchiveMaterialFile;
        entries.emplace_back(zip_uint64_t(i), name);
    }
    if (!hasMaterial)
        return fail(std::string("no ") + kArchiveMaterialFile + " at the top of the archive");

    // The material is read and checked before anything is written, so a broken one extracts nothing.
    {
        const zip_int64_t index = zip_name_locate(zip.get(), kArchiveMaterialFile, 0);
        zip_stat_t st;
        std::unique_ptr<zip_file_t, ZipFileClose> file(index < 0 ? nullptr : zip_fopen_index(zip.get(), zip_uint64_t(index), 0));
        if (!file || zip_stat_index(zip.get(), zip_uint64_t(index), 0, &st) != 0)
            return fail(std::string(kArchiveMaterialFile) + ": " + zip_strerror(zip.get()));
        if (st.size > maxInputBytes(InputKind::MaterialJson))
            return fail(std::string(kArchiveMaterialFile) + ": is " + formatBytes(st.size) + ", more than the " +
                        formatBytes(maxInputBytes(InputKind::MaterialJson)) + " limit for a material file");
        std::string text(size_t(st.size), '\0');
        char past = 0;
        if (zip_fread(file.get(), text.data(), st.size) != zip_int64_t(st.size) || zip_fread(file.get(), &past, 1) != 0)
            return fail(std::string(kArchiveMaterialFile) + ": truncated or corrupt");
        const fs::path inDestination = destination / kArchiveMaterialFile;
        std::string why;
        if (!parseMaterial(text, inDestination, &why))
            return fail(std::string(kArchiveMaterialFile) + why.substr(inDestination.string().size()));
    }

    ExtractionUndo undo;
    for (const auto& [index, name] : entries) {
        const fs::path target = destination / name;
        if (name.back() == '/') {
            undo.creatingFolder(target);
            fs::create_directories(target, ec);
            continue;
        }
        undo.creatingFolder(target.parent_path());
        fs::create_directories(target.parent_path(), ec);
        if (ec)
            return fail(target.parent_path().string() + ": cannot create folder: " + ec.message());
        zip_stat_t st;
        zip_stat_index(zip.get(), index, 0, &st);
        std::unique_ptr<zip_file_t, ZipFileClose> file(zip_fopen_index(zip.get(), index, 0));
        if (!file)
            return fail("entry \"" + name + "\": " + zip_strerror(zip.get()));
        std::string bytes(size_t(st.size), '\0');
        // libzip checks the CRC when a read reaches the end: one more read must give 0, not an error.
        char past = 0;
        if (zip_fread(file.get(), bytes.data(), st.size) != zip_int64_t(st.size) ||
            zip_fread(file.get(), &past, 1) != 0)
            return fail("entry \"" + name + "\": truncated or corrupt (" + zip_file_strerror(file.get()) + ")");
        const bool existed = fs::exists(target, ec);
        if (std::string e = writeFileAtomically(target, bytes); !e.empty())
            return fail(e);
        if (!existed)
            undo.wroteFile(target);
    }
    auto loaded = loadMaterial(destination / kArchiveMaterialFile, error);
    if (loaded)
        undo.keep();
    return loaded;
}

} // namespace lookbench
