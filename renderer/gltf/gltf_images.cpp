#include "gltf/gltf_images.h"

#include "core/input_file.h"
#include "image/rgba_reader.h"

#include <filesystem>

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <cstring>

namespace lookbench {

namespace {

bool keepImageBytes(tinygltf::Image* image, const int imageIndex, std::string* /*err*/, std::string* /*warn*/,
                    int /*reqWidth*/, int /*reqHeight*/, const unsigned char* bytes, int size, void* user)
{
    auto& images = *static_cast<EncodedImages*>(user);
    const size_t index = size_t(imageIndex);
    if (images.bytes.size() <= index) {
        images.bytes.resize(index + 1);
        images.problems.resize(index + 1);
    }
    // tinygltf passes &buffer.data[bufferView.byteOffset] and the view's length without checking that
    // the view lies inside the buffer; check here before touching a byte.
    if (image->bufferView >= 0 && images.model) {
        const auto& views = images.model->bufferViews;
        const auto& buffers = images.model->buffers;
        const auto& view = views[size_t(image->bufferView)]; // tinygltf checked the view index
        const size_t bufferSize = buffers[size_t(view.buffer)].data.size();
        if (view.byteOffset > bufferSize || view.byteLength > bufferSize - view.byteOffset) {
            images.problems[index] = "its buffer view " + std::to_string(image->bufferView) +
                                     " lies outside buffer " + std::to_string(view.buffer);
            return true;
        }
    }
    if (size <= 0 || !bytes) {
        images.problems[index] = "it has no data";
        return true;
    }
    images.bytes[index].assign(bytes, bytes + size);
    return true; // decoding happens later, and a bad image only drops the textures that use it
}

// OpenImageIO picks its reader by file extension; a memory buffer has none, so sniff the signature.
const char* extensionFor(const std::vector<unsigned char>& b)
{
    auto starts = [&](const char* magic, size_t n, size_t at = 0) {
        return b.size() >= at + n && std::memcmp(b.data() + at, magic, n) == 0;
    };
    if (starts("\x89PNG", 4))
        return "png";
    if (starts("\xFF\xD8\xFF", 3))
        return "jpg";
    if (starts("RIFF", 4) && starts("WEBP", 4, 8))
        return "webp";
    if (starts("\x76\x2F\x31\x01", 4))
        return "exr";
    if (starts("#?", 2))
        return "hdr";
    if (starts("BM", 2))
        return "bmp";
    if (starts("\xABKTX", 4))
        return nullptr; // KTX / KTX2 (KHR_texture_basisu): not decodable here
    return nullptr;
}

template <typename T>
void expandToRgba(const T* src, int channels, size_t pixelCount, T one, T* dst)
{
    for (size_t i = 0; i < pixelCount; ++i, src += channels, dst += 4) {
        if (channels <= 2) {
            dst[0] = dst[1] = dst[2] = src[0];
            dst[3] = channels == 2 ? src[1] : one;
        } else {
            dst[0] = src[0];
            dst[1] = src[1];
            dst[2] = src[2];
            dst[3] = channels >= 4 ? src[3] : one;
        }
    }
}

} // namespace

namespace {
// tinygltf's reads of external buffers and images go through the same gate as every user file, so a
// URI naming a folder, a FIFO or /dev/zero is refused with its reason instead of blocking or
// claiming "not enough memory".
bool readExternalFile(std::vector<unsigned char>* out, std::string* err, const std::string& path, void* user)
{
    if (std::string why = readInputFile(path, InputKind::Model, *out); !why.empty()) {
        if (user)
            (*static_cast<ExternalFileFailures*>(user))[path] = why;
        if (err)
            *err += why + "\n"; // tinygltf puts the path before it
        return false;
    }
    return true;
}

// tinygltf's own check opens the file, which blocks on a FIFO: a stat never does.
bool fileExists(const std::string& path, void* user)
{
    std::error_code ec;
    const bool exists = std::filesystem::exists(path, ec);
    if (!exists && user)
        (*static_cast<ExternalFileFailures*>(user))[path] = "file not found";
    return exists;
}

} // namespace

void installGuardedFileReads(tinygltf::TinyGLTF& loader, ExternalFileFailures* failures)
{
    loader.SetFsCallbacks({&fileExists, &tinygltf::ExpandFilePath, &readExternalFile, &tinygltf::WriteWholeFile,
                           failures});
}

std::string externalFileFailure(const ExternalFileFailures& failures, const std::string& uri)
{
    for (const auto& [path, why] : failures)
        if (path == uri || (path.size() > uri.size() && path.compare(path.size() - uri.size(), uri.size(), uri) == 0 &&
                            path[path.size() - uri.size() - 1] == '/'))
            return why;
    return {};
}

void installImageByteKeeper(tinygltf::TinyGLTF& loader, EncodedImages& images)
{
    loader.SetImageLoader(&keepImageBytes, &images);
}

bool decodeImage(const std::vector<unsigned char>& bytes, int maxSize, ModelImage* out, std::string* error,
                 std::vector<std::string>* notes)
{
    const char* ext = extensionFor(bytes);
    if (!ext) {
        *error = "unknown image format (not PNG, JPEG, WebP, EXR, HDR or BMP)";
        return false;
    }
    OIIO::Filesystem::IOMemReader reader(bytes.data(), bytes.size());
    OIIO::ImageSpec config, spec;
    config.attribute("oiio:UnassociatedAlpha", 1); // glTF alpha is straight, never premultiplied
    // create + set_ioproxy: OIIO 2.4's open(name, config, proxy) still tries the file system for PNG.
    auto in = OIIO::ImageInput::create(ext);
    if (!in || !in->supports("ioproxy")) {
        *error = std::string("this build of OpenImageIO cannot read ") + ext + " from memory";
        return false;
    }
    in->set_ioproxy(&reader);
    if (!in->open(std::string("memory.") + ext, spec, config)) {
        const std::string why = in->geterror();
        *error = "cannot decode the " + std::string(ext) + " data" + (why.empty() ? "" : ": " + why);
        return false;
    }
    RgbaImage image;
    if (std::string why = readRgba(*in, maxSize, false, image); !why.empty()) {
        *error = "cannot decode the " + std::string(ext) + " data: " + why;
        return false;
    }
    if (notes)
        *notes = image.notes(maxSize);
    out->width = image.width;
    out->height = image.height;
    out->channels = 4;
    out->bytesPerChannel = image.bytesPerChannel;
    out->pixels = std::move(image.texels);
    return true;
}

} // namespace lookbench
