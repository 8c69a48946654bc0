// The anisotropy direction map and the volume's thickness map on glTF models (built in code): each is
// bound at its own UV slot with glTF's channels (anisotropyTexture RG the direction in [-1, 1]
// tangent space, B times the strength; thicknessTexture G times the thickness). A map whose two
// halves differ renders each half like the uniform material it stands for, and the loader no longer
// warns about either map.
#include "gltf/gltf_loader.h"
#include "math/constants.h"
#include "math/test_gltf_fixtures.h"
#include "support/headless_renderer.h"
#include "support/test_environments.h"
#include "support/test_scenes.h"
#include "support/test_support.h"

#include <QTest>

#include <cmath>

using namespace lookbench;
using namespace lookbench::test;
using gltftest::json;

namespace {
constexpr int kSize = 96;
constexpr int kSeam = 8; // columns each side of the middle where the halves' texels blend

// A 2 x 2 quad facing the camera (+Z, tangent +X from its UVs: u grows to the right) with one
// material; texture 0 is `image` (a file beside the .gltf) when given, clamped to its edges unless
// `repeat` (REPEAT would blend the quad's border with the image's other side).
std::string writeQuad(const TempDir& dir, const std::string& stem, const json& material,
                      const std::vector<std::string>& extensions, const std::string& image = {}, bool repeat = false)
{
    gltftest::Builder b;
    b.addMesh({b.primitive({-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0}, gltftest::kQuadNormals, gltftest::kQuadUvs,
                           gltftest::kQuadIndices)});
    b.doc["meshes"][0]["primitives"][0]["material"] = 0;
    b.addNode({{"mesh", 0}});
    b.addScene({0});
    b.doc["materials"] = json::array({material});
    if (!extensions.empty()) {
        b.doc["extensionsUsed"] = extensions;
        b.doc["extensionsRequired"] = extensions;
    }
    if (!image.empty()) {
        b.doc["images"] = json::array({{{"uri", image}}});
        b.doc["textures"] = json::array({{{"source", 0}, {"sampler", 0}}});
        const int wrap = repeat ? 10497 : 33071; // GL_REPEAT, GL_CLAMP_TO_EDGE
        b.doc["samplers"] = json::array({{{"wrapS", wrap}, {"wrapT", wrap}}});
    }
    return b.write(dir.path(), stem);
}

// A 16 x 16 RGBA image in `dir`: `left` on u < 0.5, `right` on u >= 0.5.
void writeHalves(const TempDir& dir, const std::string& name, glm::u8vec3 left, glm::u8vec3 right)
{
    gltftest::writeHalves(dir.file(name), left, right);
}

std::shared_ptr<ModelData> load(const std::string& path)
{
    std::string error;
    auto model = loadGltf(path, GltfLoadOptions{}, &error);
    if (!model)
        qFatal("%s", error.c_str());
    for (const std::string& w : model->warnings)
        if (w.find("anisotropy") != std::string::npos || w.find("thickness") != std::string::npos)
            qFatal("unexpected warning: %s", w.c_str());
    return std::make_shared<ModelData>(std::move(*model));
}

SceneDescription modelScene()
{
    SceneDescription s = bareScene();
    s.objects.showSphere = false;
    s.objects.showModel = true;
    s.options.msaaSamples = 1;
    return s;
}

// The highlight's extent inside columns [x0, x1): pixels above half the region's peak luminance on
// the peak's row and column (the run stops at the region's edge).
struct Extent {
    int x = 0, y = 0;
};

Extent highlight(const HdrFrame& f, int x0, int x1)
{
    int px = x0, py = 0;
    float peak = -1.0f;
    for (int y = 0; y < f.height; ++y)
        for (int x = x0; x < x1; ++x)
            if (luminance(f.at(x, y)) > peak) {
                peak = luminance(f.at(x, y));
                px = x;
                py = y;
            }
    const auto run = [&](int dx, int dy) {
        int n = 0;
        for (int x = px + dx, y = py + dy; x >= x0 && y >= 0 && x < x1 && y < f.height; x += dx, y += dy, ++n)
            if (luminance(f.at(x, y)) < 0.5f * peak)
                break;
        return n;
    };
    return {1 + run(1, 0) + run(-1, 0), 1 + run(0, 1) + run(0, -1)};
}

// RMS of (a - b) over columns [x0, x1), relative to the RMS of b there.
double relativeRms(const HdrFrame& a, const HdrFrame& b, int x0, int x1)
{
    double diff = 0.0, ref = 0.0;
    for (int y = 0; y < a.height; ++y)
        for (int x = x0; x < x1; ++x) {
            const glm::vec3 d = a.at(x, y) - b.at(x, y);
            diff += double(glm::dot(d, d));
            ref += double(glm::dot(b.at(x, y), b.at(x, y)));
        }
    return ref > 0.0 ? std::sqrt(diff / ref) : std::sqrt(diff);
}

json metal(const json* anisotropy)
{
    json m = {{"pbrMetallicRoughness",
               {{"baseColorFactor", {0.9, 0.9, 0.9, 1.0}}, {"metallicFactor", 1.0}, {"roughnessFactor", 0.15}}}};
    if (anisotropy)
        m["extensions"]["KHR_materials_anisotropy"] = *anisotropy;
    return m;
}

json glass(const json* volume)
{
    json m = {{"pbrMetallicRoughness",
               {{"baseColorFactor", {1.0, 1.0, 1.0, 1.0}}, {"metallicFactor", 0.0}, {"roughnessFactor", 0.1}}},
              {"extensions", {{"KHR_materials_transmission", {{"transmissionFactor", 1.0}}}}}};
    if (volume)
        m["extensions"]["KHR_materials_volume"] = *volume;
    return m;
}
} // namespace

class GltfModelLobeMapsTest : public QObject {
    Q_OBJECT
    std::unique_ptr<HeadlessContext> m_context;

    // The metal quad under a point light behind the camera, placed so that its mirror highlight falls
    // on the quad at x = highlightX (camera at z 3.2, light at z 4.5: x_light = x (3.2 + 4.5) / 3.2).
    HdrFrame litMetal(const std::shared_ptr<ModelData>& model, float highlightX)
    {
        HeadlessRenderer gpu;
        gpu.renderer.setModel(model);
        SceneDescription s = modelScene();
        s.light.enabled = true;
        s.light.position = glm::vec3(highlightX * (3.2f + 4.5f) / 3.2f, 0.0f, 4.5f);
        s.light.intensity = 4.0f;
        HdrFrame f = gpu.renderHdr(s, kSize, kSize);
        if (!f.allFinite())
            qFatal("non-finite pixels");
        return f;
    }

    HdrFrame furnace(const std::shared_ptr<ModelData>& model)
    {
        HeadlessRenderer gpu(makeConstantEnvironment(glm::vec3(1.0f)));
        gpu.renderer.setModel(model);
        SceneDescription s = modelScene();
        s.environment.background = BackgroundMode::SolidColor;
        s.environment.backgroundColor = glm::vec3(0.0f);
        HdrFrame f = gpu.renderHdr(s, kSize, kSize);
        if (!f.allFinite())
            qFatal("non-finite pixels");
        return f;
    }

private slots:
    void initTestCase() { m_context = requireContext(); }

    // Left half direction +T (RG = (1, 0.5)), right half +B (RG = (0.5, 1)), B = 1: the highlight on
    // the left is stretched along x like the factor-only quad, on the right along y like the quad
    // turned by pi/2. A map with B = 0 scales the strength to 0: a round highlight, as without it.
    void directionMapTurnsTheHighlightPerHalf()
    {
        TempDir dir;
        writeHalves(dir, "direction.png", {255, 128, 255}, {128, 255, 255});
        writeHalves(dir, "weak.png", {255, 128, 0}, {255, 128, 0});
        // 8-bit 128 decodes to 2 * 128 / 255 - 1 = 0.0039, not 0: the references are turned by the same
        // 0.2 degrees the texels are, so the comparison sees the binding, not the encoding.
        const double off = 2.0 * 128.0 / 255.0 - 1.0;
        const json along = {{"anisotropyStrength", 0.8}, {"anisotropyRotation", std::atan2(off, 1.0)}};
        const json turned = {{"anisotropyStrength", 0.8}, {"anisotropyRotation", std::atan2(1.0, off)}};
        const json mapped = {{"anisotropyStrength", 0.8}, {"anisotropyTexture", {{"index", 0}}}};
        const std::vector<std::string> ext = {"KHR_materials_anisotropy"};
        const auto plainModel = load(writeQuad(dir, "plain", metal(nullptr), {}));
        const auto alongModel = load(writeQuad(dir, "along", metal(&along), ext));
        const auto turnedModel = load(writeQuad(dir, "turned", metal(&turned), ext));
        const auto mappedModel = load(writeQuad(dir, "mapped", metal(&mapped), ext, "direction.png"));
        const auto weakModel = load(writeQuad(dir, "weak", metal(&mapped), ext, "weak.png"));
        QVERIFY(mappedModel->materials.at(0).anisotropy.texture >= 0);

        // The quad covers about columns 12..84 of 96, 4.5 pixels per texel: the bilinear seam between
        // the halves spans 4.5 pixels each side of the middle, left out with some margin.
        const int mid = kSize / 2, leftEnd = mid - kSeam, rightStart = mid + kSeam;
        const HdrFrame mappedLeft = litMetal(mappedModel, -0.5f), mappedRight = litMetal(mappedModel, 0.5f);
        const HdrFrame alongLeft = litMetal(alongModel, -0.5f), turnedRight = litMetal(turnedModel, 0.5f);
        const HdrFrame plainLeft = litMetal(plainModel, -0.5f), weakLeft = litMetal(weakModel, -0.5f);
        const Extent ml = highlight(mappedLeft, 0, leftEnd), mr = highlight(mappedRight, rightStart, kSize);
        const Extent al = highlight(alongLeft, 0, leftEnd), tr = highlight(turnedRight, rightStart, kSize);
        const Extent pl = highlight(plainLeft, 0, leftEnd), wl = highlight(weakLeft, 0, leftEnd);
        const double leftRms = relativeRms(mappedLeft, alongLeft, 0, leftEnd);
        const double rightRms = relativeRms(mappedRight, turnedRight, rightStart, kSize);
        const double weakRms = relativeRms(weakLeft, plainLeft, 0, leftEnd);
        qInfo("highlight extent x by y (px): mapped left %d x %d (factor only %d x %d), mapped right %d x %d "
              "(turned pi/2 %d x %d), B = 0 %d x %d (plain %d x %d)",
              ml.x, ml.y, al.x, al.y, mr.x, mr.y, tr.x, tr.y, wl.x, wl.y, pl.x, pl.y);
        qInfo("relative RMS: mapped left vs factor only %.2e, mapped right vs turned %.2e, B = 0 vs plain %.2e",
              leftRms, rightRms, weakRms);
        QVERIFY2(ml.x >= 2 * ml.y, "left half stretched along x");
        QVERIFY2(mr.y >= 2 * mr.x, "right half stretched along y");
        QVERIFY(std::abs(wl.x - wl.y) <= 1);
        // Away from the seam the halves are the uniform materials they encode (1e-3: half-float
        // rounding). At strength 0 the anisotropic path's height-correlated Smith differs from the
        // isotropic lights' Karis remapping (docs/lobe-anisotropy.md): 2 % allowed there.
        QVERIFY2(leftRms < 1e-3, qPrintable(QString::number(leftRms)));
        QVERIFY2(rightRms < 1e-3, qPrintable(QString::number(rightRms)));
        QVERIFY2(weakRms < 0.02, qPrintable(QString::number(weakRms)));
    }

    // Thickness map G = 0 on the left, 1 on the right, factor 1, attenuation (1, 0.1, 0.1) at distance
    // 1: under a constant white environment (where the lookup direction does not matter) the left
    // transmits like glass without a volume, the right absorbs green and blue like the uniform volume.
    void thicknessMapAttenuatesOneHalf()
    {
        TempDir dir;
        writeHalves(dir, "thickness.png", {255, 0, 255}, {0, 255, 0}); // only G counts
        const json uniform = {{"thicknessFactor", 1.0}, {"attenuationColor", {1.0, 0.1, 0.1}}, {"attenuationDistance", 1.0}};
        json mapped = uniform;
        mapped["thicknessTexture"] = {{"index", 0}};
        const std::vector<std::string> ext = {"KHR_materials_transmission", "KHR_materials_volume"};
        const auto thinModel = load(writeQuad(dir, "thin", glass(nullptr), {"KHR_materials_transmission"}));
        const auto uniformModel = load(writeQuad(dir, "uniform", glass(&uniform), ext));
        const auto mappedModel = load(writeQuad(dir, "mapped", glass(&mapped), ext, "thickness.png"));
        QVERIFY(mappedModel->materials.at(0).thickness.texture >= 0);
        const HdrFrame thin = furnace(thinModel), full = furnace(uniformModel), half = furnace(mappedModel);
        const int y = kSize / 2, left = kSize / 2 - kSize / 6, right = kSize / 2 + kSize / 6;
        qInfo("green at left / right: thin %.4f / %.4f, uniform volume %.4f / %.4f, thickness map %.4f / %.4f",
              double(thin.at(left, y).g), double(thin.at(right, y).g), double(full.at(left, y).g),
              double(full.at(right, y).g), double(half.at(left, y).g), double(half.at(right, y).g));
        const double leftRms = relativeRms(half, thin, 0, kSize / 2 - kSeam);
        const double rightRms = relativeRms(half, full, kSize / 2 + kSeam, kSize);
        qInfo("relative RMS: mapped left vs thin %.2e, mapped right vs uniform volume %.2e", leftRms, rightRms);
        // Through thickness 1, green keeps 0.1 of the thin glass's transmitted part.
        QVERIFY(full.at(right, y).g < 0.5f * thin.at(right, y).g);
        QVERIFY(half.at(right, y).g < 0.5f * half.at(left, y).g);
        QVERIFY2(leftRms < 1e-3, qPrintable(QString::number(leftRms)));
        QVERIFY2(rightRms < 1e-3, qPrintable(QString::number(rightRms)));
    }

    // Each map reads its own texCoord and KHR_texture_transform: an offset of half the image moves the
    // thickness halves to the other sides.
    void thicknessMapFollowsItsTransform()
    {
        TempDir dir;
        writeHalves(dir, "thickness.png", {0, 0, 0}, {0, 255, 0});
        json volume = {{"thicknessFactor", 1.0}, {"attenuationColor", {1.0, 0.1, 0.1}}, {"attenuationDistance", 1.0},
                       {"thicknessTexture",
                        {{"index", 0}, {"extensions", {{"KHR_texture_transform", {{"offset", {0.5, 0.0}}}}}}}}};
        const std::vector<std::string> ext = {"KHR_materials_transmission", "KHR_materials_volume",
                                              "KHR_texture_transform"};
        const auto model = load(writeQuad(dir, "shifted", glass(&volume), ext, "thickness.png", true));
        // With the whole image shifted by 0.5 in u, REPEAT wraps the thick half onto the quad's left.
        QVERIFY(model->materials.at(0).thickness.uvTransform[2][0] == 0.5f);
        const HdrFrame f = furnace(model);
        const int y = kSize / 2, left = kSize / 2 - kSize / 6, right = kSize / 2 + kSize / 6;
        qInfo("green with the map shifted by half: left %.4f right %.4f", double(f.at(left, y).g),
              double(f.at(right, y).g));
        QVERIFY(f.at(left, y).g < 0.5f * f.at(right, y).g);
    }
};

QTEST_GUILESS_MAIN(GltfModelLobeMapsTest)
#include "test_gltf_model_lobe_maps.moc"
