#include "gltf/material_gltf_textures.h"

#include "core/file_names.h"
#include "core/input_file.h"
#include "image/rgba_reader.h"
#include "material/orm_packing.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <vector>

namespace lookbench {
namespace fs = std::filesystem;

std::string readTextureFile(const fs::path& path, std::string& bytes)
{
    const std::string why = readInputFile(path, InputKind::Texture, bytes);
    return why.empty() ? why : path.string() + ": " + why;
}

std::optional<GltfImageBytes> gltfImageBytes(const fs::path& source, bool flipGreen, std::string* error)
{
    const std::string ext = lowerExtension(source);
    const bool png = ext == ".png", jpeg = ext == ".jpg" || ext == ".jpeg";
    if ((png || jpeg) && !flipGreen) {
        std::string bytes;
        if (std::string why = readTextureFile(source, bytes); !why.empty()) {
            *error = why;
            return std::nullopt;
        }
        return GltfImageBytes{std::move(bytes), png ? ".png" : ".jpg", png ? "image/png" : "image/jpeg"};
    }
    if (std::string why = checkInputFile(source, InputKind::Texture); !why.empty()) {
        *error = source.string() + ": " + why;
        return std::nullopt;
    }
    OIIO::ImageBuf in(source.string(), 0, 0, nullptr, &unassociatedAlphaConfig());
    if (!in.read(0, 0, true, OIIO::TypeDesc::FLOAT)) {
        *error = source.string() + ": cannot read the texture: " + in.geterror();
        return std::nullopt;
    }
    OIIO::ImageBuf image = in;
    if (flipGreen && in.nchannels() >= 2) {
        // g' = 1 - g: a DirectX normal map in the OpenGL convention glTF uses.
        std::vector<float> scale(size_t(in.nchannels()), 1.0f), offset(size_t(in.nchannels()), 0.0f);
        scale[1] = -1.0f;
        offset[1] = 1.0f;
        image = OIIO::ImageBufAlgo::mad(in, scale, offset);
    }
    const OIIO::TypeDesc stored = in.nativespec().format;
    const OIIO::TypeDesc format = stored.size() > 1 ? OIIO::TypeDesc::UINT16 : OIIO::TypeDesc::UINT8;
    std::vector<unsigned char> encoded;
    OIIO::Filesystem::IOVecOutput proxy(encoded);
    image.set_write_ioproxy(&proxy);
    if (!image.write("texture.png", format, "png")) {
        *error = source.string() + ": cannot encode the texture as PNG: " + image.geterror();
        return std::nullopt;
    }
    return GltfImageBytes{std::string(encoded.begin(), encoded.end()), ".png", "image/png"};
}

std::optional<GltfImageBytes> packedOrmBytes(const OrmInputs& inputs, std::string* error)
{
    constexpr int kMaxSide = 16384; // the texture-size limit the packing reads to (as a GPU would)
    const PackedOrm packed = packOrm(inputs, kMaxSide);
    if (!packed.errors.empty()) {
        *error = packed.errors.front();
        return std::nullopt;
    }
    if (packed.width == 0) {
        *error = "orm: nothing to pack";
        return std::nullopt;
    }
    OIIO::ImageBuf image(OIIO::ImageSpec(packed.width, packed.height, 3, OIIO::TypeDesc::FLOAT));
    for (int y = 0; y < packed.height; ++y)
        for (int x = 0; x < packed.width; ++x)
            image.setpixel(x, y, &packed.rgba[(size_t(y) * size_t(packed.width) + size_t(x)) * 4], 3);
    std::vector<unsigned char> encoded;
    OIIO::Filesystem::IOVecOutput proxy(encoded);
    image.set_write_ioproxy(&proxy);
    if (!image.write("orm.png", OIIO::TypeDesc::UINT16, "png")) {
        *error = "orm: cannot encode the packed map as PNG: " + image.geterror();
        return std::nullopt;
    }
    return GltfImageBytes{std::string(encoded.begin(), encoded.end()), ".png", "image/png"};
}

} // namespace lookbench
