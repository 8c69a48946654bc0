// glTF materials rendered end to end (issue 6): a quad written as a .gltf with PNG textures in a
// temporary folder, loaded with loadGltf and drawn by SceneRenderer at 64 x 64. Checked:
//  - per-slot KHR_texture_transform (T * R * S) and texCoord 0 / 1: with NEAREST sampling the texel
//    that the transform sends a pixel to is predicted on the CPU (pixel -> ray -> quad UV -> the
//    spec's formulas written out here, not the loader's matrix) and must be the texel drawn;
//  - the rotation's direction (counter-clockwise in glTF's v-down UV space, the ratified spec and
//    the Khronos TextureTransformTest model) at a probe pixel, 90 degrees against 0;
//  - emissive * KHR_materials_emissive_strength through the display transform (tonemap::displayPixel);
//  - base colour on TEXCOORD_1 against the linear combination of a black and a white untextured quad;
//  - occlusion from its own image and UVs (with and without metallicRoughness) against one packed
//    1 x 1 ORM texture holding the predicted texels, and a packed ORM sampled once (one map);
//  - a normal map under a 90 degree transform against the un-transformed map with the normals
//    rotated the same way, for vertex tangents and for the derivative frame;
//  - a golden image of the quad with every slot textured (tests/data/gltf_golden_textured.exr).
//
// Golden mode: compare (default); to regenerate the EXR from this build (after a deliberate change),
//   LOOKBENCH_UPDATE_GOLDEN=1 build/tests/renderer_test_gltf_render texturedQuadMatchesTheGolden
// which rewrites tests/data/gltf_golden_textured.exr and passes. Tolerances are given where used.
#include "math/tonemap.h"
#include "render/model_gpu.h"
#include "support/headless_renderer.h"
#include "support/test_environments.h"
#include "test_gltf_render_support.h"

#include <OpenImageIO/imageio.h>
#include <glm/gtc/constants.hpp>

#include <QTest>

#include <cmath>
#include <functional>
#include <map>
#include <set>

using namespace lookbench;
using namespace lookbench::test;
using namespace lookbench::test::gltfrender;


class GltfRenderTest : public QObject {
    Q_OBJECT
    std::unique_ptr<HeadlessContext> m_context;
    std::unique_ptr<HeadlessRenderer> m_gpu;
    Files m_files;

    // Renders through the shared renderer, or with `ownPrograms` through a fresh shader library so
    // Frame::key lists exactly the permutation defines the model's program was compiled with.
    Frame render(const ModelData& model, const SceneDescription& scene,
                 std::shared_ptr<EnvironmentMaps> environment = nullptr, bool ownPrograms = false)
    {
        std::unique_ptr<HeadlessRenderer> own;
        HeadlessRenderer* gpu = m_gpu.get();
        if (ownPrograms) {
            own = std::make_unique<HeadlessRenderer>();
            gpu = own.get();
        }
        gpu->renderer.setEnvironment(std::move(environment));
        gpu->renderer.setModel(std::make_shared<ModelData>(model));
        DisplayFrame shown = gpu->renderDisplay(scene, kSize, kSize);
        Frame f;
        f.hdr = std::move(shown.hdr);
        f.display = std::move(shown.display);
        // The sphere and plane are hidden, so the only PBR program compiled is the model's.
        if (own)
            for (const char* d : {"HAS_BASE_COLOR_MAP", "HAS_ORM_MAP", "HAS_OCCLUSION_MAP", "HAS_NORMAL_MAP",
                                  "HAS_EMISSIVE_MAP", "HAS_VERTEX_TANGENTS", "HAS_TEXTURE_TRANSFORMS", "HAS_UV1"})
                if (own->shaders.anyProgramDefines(d))
                    f.key += std::string(d) + "|";
        f.errors = gpu->renderer.takeTextureErrors();
        gpu->renderer.setModel(nullptr);
        return f;
    }

    // Emissive-only material: `slot` reads `image` as the emissive texture; IBL and light off, so
    // the frame is emissiveFactor * strength * texel exactly.
    ModelData emissiveQuad(const Slot& slot, const Image& image, glm::vec3 factor, float strength)
    {
        ModelSpec spec;
        spec.images = {image};
        spec.material = {{"emissiveTexture", slot.info(0)},
                         {"emissiveFactor", {factor.r, factor.g, factor.b}},
                         {"pbrMetallicRoughness", {{"baseColorFactor", {0, 0, 0, 1}}}}};
        spec.material["extensions"]["KHR_materials_emissive_strength"] = {{"emissiveStrength", strength}};
        return m_files.load(spec);
    }

    // A lit material: white constant environment (occlusion acts on it) plus a point light to the
    // upper right (normals act on it); `configure` adds the textures under test.
    static SceneDescription litScene()
    {
        SceneDescription s = quadScene();
        s.light.enabled = true;
        s.light.position = glm::vec3(2.0f, 1.5f, 2.5f);
        s.light.intensity = 8.0f;
        return s;
    }
    static json litMaterial(json pbrExtra = json::object())
    {
        json pbr = {{"baseColorFactor", {0.8, 0.7, 0.6, 1.0}}, {"metallicFactor", 0.5}, {"roughnessFactor", 0.9}};
        pbr.update(pbrExtra);
        return {{"pbrMetallicRoughness", pbr}};
    }

private slots:
    void initTestCase()
    {
        m_context = requireContext();
        m_gpu = std::make_unique<HeadlessRenderer>();
    }

    void emissiveTexelLandsWhereTheTransformSendsIt()
    {
        const Slot slot{1, {0.1f, 0.2f}, {2.0f, 1.5f}, glm::radians(30.0f)};
        const Image image = distinctTexels(4, 4);
        const glm::vec3 factor(1.0f, 0.8f, 0.6f);
        const float strength = 2.5f;
        const SceneDescription scene = quadScene();
        const Frame f = render(emissiveQuad(slot, image, factor, strength), scene, nullptr, true);
        QVERIFY2(f.errors.empty(), f.errors.empty() ? "" : f.errors[0].c_str());
        QVERIFY2(f.key.find("HAS_TEXTURE_TRANSFORMS") != std::string::npos && f.key.find("HAS_UV1") != std::string::npos,
                 f.key.c_str());
        const std::vector<Probe> ps = probes(scene, {{slot, image.w, image.h}});
        std::set<std::pair<int, int>> seen;
        float worst = 0.0f, worstDisplay = 0.0f;
        for (const Probe& p : ps) {
            const glm::vec3 expected = factor * strength * srgbTexel(image.at(p.texels[0]));
            const glm::vec3 got = f.at(p);
            const float tol = srgbTolerance(expected, factor * strength);
            QVERIFY2(maxAbs(got, expected) <= tol, qPrintable(QString("pixel %1,%2: ").arg(p.x).arg(p.y) + str(got) +
                                                               " expected " + str(expected)));
            worst = std::max(worst, maxAbs(got, expected));
            // Through the display pass (default look: PBR Neutral, sRGB): one 8-bit step for the
            // rounding of the encoded value, half a step for the sampler's sRGB decode above.
            const glm::vec3 shown = tonemap::displayPixel(expected, scene.display) * 255.0f;
            const size_t i = (size_t(p.y) * kSize + size_t(p.x)) * 4;
            const glm::vec3 drawn(f.display[i], f.display[i + 1], f.display[i + 2]);
            QVERIFY2(maxAbs(drawn, shown) <= 1.5f, str(drawn) + " vs display reference " + str(shown));
            worstDisplay = std::max(worstDisplay, maxAbs(drawn, shown));
            seen.insert({p.texels[0].x, p.texels[0].y});
        }
        qInfo("%zu probe pixels on %zu texels: max HDR error %.3g, max display error %.3g / 255", ps.size(),
              seen.size(), worst, worstDisplay);
        QVERIFY2(seen.size() >= 8, "the probes must cover many texels of the transformed checker");
    }

    void rotationIsCounterClockwiseInUvSpace()
    {
        // 2 x 2 texels, each its own colour. At uv (0.3, 0.7): rotation 0 reads texel (0, 1); the
        // spec's 90 degrees, uv' = (v, -u) = (0.7, -0.3) -> repeat (0.7, 0.7), reads texel (1, 1); the
        // opposite sense, (-v, u) = (-0.7, 0.3) -> (0.3, 0.3), would read texel (0, 0).
        const Image image = distinctTexels(2, 2);
        const SceneDescription scene = quadScene();
        const Slot none{0, {0, 0}, {1, 1}, 0.0f}, quarter{0, {0, 0}, {1, 1}, glm::half_pi<float>()};
        const Frame f0 = render(emissiveQuad(none, image, glm::vec3(1.0f), 1.0f), scene);
        const Frame f90 = render(emissiveQuad(quarter, image, glm::vec3(1.0f), 1.0f), scene);
        const std::vector<Probe> ps = probes(scene, {{none, 2, 2}, {quarter, 2, 2}});
        const Probe* best = nullptr;
        for (const Probe& p : ps)
            if (!best || glm::length(p.uv0 - glm::vec2(0.3f, 0.7f)) < glm::length(best->uv0 - glm::vec2(0.3f, 0.7f)))
                best = &p;
        QVERIFY(best && glm::length(best->uv0 - glm::vec2(0.3f, 0.7f)) < 0.05f);
        QVERIFY(best->texels[0] == glm::ivec2(0, 1));
        QVERIFY(best->texels[1] == glm::ivec2(1, 1));
        const glm::vec3 a = f0.at(*best), b = f90.at(*best);
        qInfo("probe %d,%d: rotation 0 -> %s, 90 deg -> %s", best->x, best->y, str(a).constData(), str(b).constData());
        QVERIFY2(maxAbs(a, srgbTexel(image.at({0, 1}))) <= srgbTolerance(a, glm::vec3(1.0f)), str(a));
        QVERIFY2(maxAbs(b, srgbTexel(image.at({1, 1}))) <= srgbTolerance(b, glm::vec3(1.0f)), str(b));
        QVERIFY2(maxAbs(b, srgbTexel(image.at({0, 0}))) > 0.1f, "rotated the wrong way");
    }

    void scaleAndOffsetAloneKeepThePlainProgram()
    {
        // Every slot on TEXCOORD_0 with one scale + offset: the vertex stage's tiling does it, no
        // per-slot UVs in the permutation, and the texels still land as predicted.
        const Slot slot{0, {0.25f, -0.1f}, {1.5f, 2.0f}, 0.0f};
        const Image image = distinctTexels(4, 4);
        const SceneDescription scene = quadScene();
        const Frame f = render(emissiveQuad(slot, image, glm::vec3(1.0f), 1.0f), scene, nullptr, true);
        QVERIFY2(f.key.find("HAS_TEXTURE_TRANSFORMS") == std::string::npos, f.key.c_str());
        const std::vector<Probe> ps = probes(scene, {{slot, 4, 4}});
        QVERIFY(ps.size() > 100);
        for (const Probe& p : ps)
            QVERIFY2(maxAbs(f.at(p), srgbTexel(image.at(p.texels[0]))) <= srgbTolerance(f.at(p), glm::vec3(1.0f)),
                     str(f.at(p)));
    }

    void baseColourOnTexCoord1WithRotationAndScale()
    {
        // Shading is linear in the base colour for a fixed surface, so at each pixel
        // textured = texel * white + (1 - texel) * black, per channel, with white and black the same
        // quad untextured (dielectric, rough; white environment plus the light).
        const Slot slot{1, {0.3f, 0.1f}, {1.5f, 2.0f}, glm::radians(-40.0f)};
        const Image image = distinctTexels(4, 4);
        const SceneDescription scene = litScene();
        const auto env = makeConstantEnvironment(glm::vec3(1.0f));
        const auto quad = [&](json pbr, std::vector<Image> images) {
            ModelSpec spec;
            spec.images = std::move(images);
            pbr.update({{"metallicFactor", 0.0}, {"roughnessFactor", 0.7}});
            spec.material = {{"pbrMetallicRoughness", pbr}};
            return m_files.load(spec);
        };
        const Frame white = render(quad({{"baseColorFactor", {1, 1, 1, 1}}}, {}), scene, env);
        const Frame black = render(quad({{"baseColorFactor", {0, 0, 0, 1}}}, {}), scene, env);
        const Frame textured = render(quad({{"baseColorTexture", slot.info(0)}}, {image}), scene, env, true);
        QVERIFY2(textured.key.find("HAS_UV1") != std::string::npos, textured.key.c_str());
        const std::vector<Probe> ps = probes(scene, {{slot, 4, 4}});
        std::set<std::pair<int, int>> seen;
        float worst = 0.0f;
        for (const Probe& p : ps) {
            const glm::vec3 t = srgbTexel(image.at(p.texels[0]));
            const glm::vec3 expected = t * white.at(p) + (1.0f - t) * black.at(p);
            // The sampler's sRGB decode (srgbTolerance) times the white frame, and two more half-float frames.
            const float tol = srgbTolerance(expected, white.at(p)) + 2.0f * std::max({expected.r, expected.g, expected.b}) / 2048.0f;
            QVERIFY2(maxAbs(textured.at(p), expected) <= tol, str(textured.at(p)) + " expected " + str(expected));
            worst = std::max(worst, maxAbs(textured.at(p), expected));
            seen.insert({p.texels[0].x, p.texels[0].y});
        }
        qInfo("%zu probes on %zu texels, max error %.3g", ps.size(), seen.size(), worst);
        QVERIFY(seen.size() >= 8);
    }

    void occlusionFromItsOwnImageAndUvs_data()
    {
        QTest::addColumn<bool>("withMetallicRoughness");
        QTest::newRow("beside metallicRoughness in another image") << true;
        QTest::newRow("without metallicRoughness") << false;
    }

    void occlusionFromItsOwnImageAndUvs()
    {
        QFETCH(bool, withMetallicRoughness);
        // Occlusion on TEXCOORD_1, rotated and scaled, strength 0.8; metallicRoughness on TEXCOORD_0
        // in a different image. Reference: one 1 x 1 packed ORM image holding the predicted texels
        // (the path that samples R from the ORM map), rendered per distinct combination.
        const Slot occSlot{1, {0.0f, 0.5f}, {2.0f, 2.0f}, glm::half_pi<float>()};
        const Slot mrSlot{0, {0, 0}, {1, 1}, 0.0f};
        const Image occ = makeImage(2, 2, [](int x, int y) { return glm::u8vec4(40 + 150 * x + 60 * y, 0, 0, 255); });
        const Image mr = makeImage(2, 2, [](int x, int y) { return glm::u8vec4(0, 90 + 150 * x, 60 + 190 * y, 255); });
        const float strength = 0.8f;
        const SceneDescription scene = litScene();
        const auto env = makeConstantEnvironment(glm::vec3(1.0f));

        ModelSpec spec;
        spec.images = {occ};
        spec.material = litMaterial();
        spec.material["occlusionTexture"] = occSlot.info(0);
        spec.material["occlusionTexture"]["strength"] = strength;
        if (withMetallicRoughness) {
            spec.images.push_back(mr);
            spec.material["pbrMetallicRoughness"]["metallicRoughnessTexture"] = mrSlot.info(1);
        }
        const Frame f = render(m_files.load(spec), scene, env, true);
        QVERIFY2(f.key.find("HAS_OCCLUSION_MAP") != std::string::npos, f.key.c_str());
        QCOMPARE(f.key.find("HAS_ORM_MAP") != std::string::npos, withMetallicRoughness);

        std::vector<SlotUse> uses = {{occSlot, 2, 2}, {mrSlot, 2, 2}};
        const std::vector<Probe> ps = probes(scene, uses);
        std::map<std::pair<int, int>, Frame> references; // (occlusion byte, mr texel index) -> frame
        float worst = 0.0f;
        float darkest = 1e9f, brightest = 0.0f;
        for (const Probe& p : ps) {
            const glm::u8vec4 o = occ.at(p.texels[0]);
            const glm::u8vec4 m = withMetallicRoughness ? mr.at(p.texels[1]) : glm::u8vec4(0, 255, 255, 255);
            const auto id = std::make_pair(int(o.r), int(m.g) * 256 + int(m.b));
            if (!references.count(id)) {
                ModelSpec ref;
                ref.images = {makeImage(1, 1, [&](int, int) { return glm::u8vec4(o.r, m.g, m.b, 255); })};
                ref.material = litMaterial({{"metallicRoughnessTexture", {{"index", 0}}}});
                ref.material["occlusionTexture"] = {{"index", 0}, {"strength", strength}};
                Frame r = render(m_files.load(ref), scene, env, references.empty());
                if (references.empty()) // packed: one ORM map, no occlusion map
                    QVERIFY2(r.key.find("HAS_ORM_MAP") != std::string::npos &&
                                 r.key.find("HAS_OCCLUSION_MAP") == std::string::npos, r.key.c_str());
                references.emplace(id, std::move(r));
            }
            const glm::vec3 expected = references.at(id).at(p);
            // The same shading of the same texel values: only rounding differs (half-float frames).
            QVERIFY2(maxAbs(f.at(p), expected) <= 1e-3f,
                     qPrintable(QString("pixel %1,%2 ao byte %3: ").arg(p.x).arg(p.y).arg(o.r) + str(f.at(p)) +
                                " expected " + str(expected)));
            worst = std::max(worst, maxAbs(f.at(p), expected));
            darkest = std::min(darkest, luminance(f.at(p)));
            brightest = std::max(brightest, luminance(f.at(p)));
        }
        qInfo("%zu probes, %zu texel combinations, max error %.3g, luminance %.3f .. %.3f", ps.size(),
              references.size(), worst, darkest, brightest);
        QVERIFY(references.size() >= 4);
        QVERIFY2(brightest > 1.2f * darkest, "occlusion must visibly change the image");
    }

    void packedOrmIsSampledOnce()
    {
        // metallicRoughness and occlusion naming one image with the same UVs: one ORM map, no
        // occlusion map, and the same pixels as when the occlusion is a separate copy of the image.
        const Image orm = makeImage(2, 2, [](int x, int y) { return glm::u8vec4(50 + 180 * x, 80 + 150 * y, 200, 255); });
        const Slot slot{0, {0.1f, 0.0f}, {1.0f, 1.0f}, glm::radians(20.0f)};
        const SceneDescription scene = litScene();
        const auto env = makeConstantEnvironment(glm::vec3(1.0f));
        ModelSpec shared;
        shared.images = {orm};
        shared.material = litMaterial({{"metallicRoughnessTexture", slot.info(0)}});
        shared.material["occlusionTexture"] = slot.info(0);
        const ModelData sharedModel = m_files.load(shared);
        QVERIFY(sharedModel.materials[0].ormSharedImage);
        ModelSpec copied = shared;
        copied.images = {orm, orm};
        copied.material["occlusionTexture"] = slot.info(1);
        const Frame once = render(sharedModel, scene, env, true);
        const Frame twice = render(m_files.load(copied), scene, env, true);
        QVERIFY2(once.key.find("HAS_ORM_MAP") != std::string::npos &&
                     once.key.find("HAS_OCCLUSION_MAP") == std::string::npos, once.key.c_str());
        QVERIFY2(twice.key.find("HAS_OCCLUSION_MAP") != std::string::npos, twice.key.c_str());
        const std::vector<Probe> ps = probes(scene, {{slot, 2, 2}});
        QVERIFY(ps.size() > 100);
        for (const Probe& p : ps)
            QVERIFY2(maxAbs(once.at(p), twice.at(p)) <= 1e-3f, str(once.at(p)) + " vs " + str(twice.at(p)));

        // One image and texture, occlusion at other UVs: a second fetch of the same GL texture, no
        // second upload (the GPU bytes equal the packed model's) and no pixels combined on the CPU.
        ModelSpec otherUvs = shared;
        otherUvs.material["occlusionTexture"] = Slot{1, {0.5f, 0.0f}, {2.0f, 2.0f}, 0.0f}.info(0);
        const ModelData otherModel = m_files.load(otherUvs);
        QCOMPARE(otherModel.textures.size(), sharedModel.textures.size());
        QCOMPARE(render::ModelGpu(otherModel).gpuBytes(), render::ModelGpu(sharedModel).gpuBytes());
        const Frame other = render(otherModel, scene, env, true);
        QVERIFY2(other.key.find("HAS_OCCLUSION_MAP") != std::string::npos, other.key.c_str());
    }

    void normalMapFollowsTheRotatedFrame_data()
    {
        QTest::addColumn<bool>("vertexTangents");
        QTest::newRow("vertex tangents") << true;
        QTest::newRow("derivative frame") << false;
    }

    void normalMapFollowsTheRotatedFrame()
    {
        QFETCH(bool, vertexTangents);
        // Under uv' = (v, -u) (90 degrees) the texture's +u' runs along -B and its +v' toward -T of the
        // quad, so a texel (x, y, z) means (y, -x, z) in the un-rotated frame: bytes (G, 255 - R, B).
        const Image normals = makeImage(2, 2, [](int x, int y) {
            const std::uint8_t tilt[2][2][2] = {{{200, 128}, {128, 60}}, {{70, 170}, {180, 190}}};
            return glm::u8vec4(tilt[y][x][0], tilt[y][x][1], 220, 255);
        });
        const Slot quarter{0, {0, 0}, {1, 1}, glm::half_pi<float>()};
        const SceneDescription scene = litScene();
        const auto quad = [&](const Image& img, const Slot& slot) {
            ModelSpec spec;
            spec.images = {img};
            spec.material = litMaterial({{"metallicFactor", 0.0}, {"roughnessFactor", 0.5}});
            spec.material["normalTexture"] = slot.info(0);
            return m_files.load(spec, vertexTangents);
        };
        const Frame f = render(quad(normals, quarter), scene, nullptr, true);
        QCOMPARE(f.key.find("HAS_VERTEX_TANGENTS") != std::string::npos, vertexTangents);
        const std::vector<Probe> ps = probes(scene, {{quarter, 2, 2}});
        std::map<std::pair<int, int>, std::pair<Frame, Frame>> refs; // texel -> (rotated, unrotated)
        float worst = 0.0f, ignoredFrame = 0.0f;
        for (const Probe& p : ps) {
            const glm::ivec2 t = p.texels[0];
            if (!refs.count({t.x, t.y})) {
                const glm::u8vec4 n = normals.at(t);
                const Image rotated = makeImage(1, 1, [&](int, int) {
                    return glm::u8vec4(n.g, std::uint8_t(255 - n.r), n.b, 255);
                });
                const Image plain = makeImage(1, 1, [&](int, int) { return n; });
                refs.emplace(std::make_pair(t.x, t.y), std::make_pair(render(quad(rotated, Slot{}), scene),
                                                                      render(quad(plain, Slot{}), scene)));
            }
            const auto& [rotatedRef, plainRef] = refs.at({t.x, t.y});
            // The same normal in the same frame up to fp32 frame arithmetic and half-float storage.
            const float tol = 2e-3f * std::max(1.0f, luminance(rotatedRef.at(p)));
            QVERIFY2(maxAbs(f.at(p), rotatedRef.at(p)) <= tol, qPrintable(QString("pixel %1,%2: ").arg(p.x).arg(p.y) +
                                                                          str(f.at(p)) + " expected " +
                                                                          str(rotatedRef.at(p))));
            worst = std::max(worst, maxAbs(f.at(p), rotatedRef.at(p)));
            ignoredFrame = std::max(ignoredFrame, maxAbs(f.at(p), plainRef.at(p)));
        }
        qInfo("%zu probes, max error %.3g; ignoring the rotation would be off by %.3g", ps.size(), worst,
              ignoredFrame);
        QVERIFY(refs.size() == 4);
        QVERIFY2(ignoredFrame > 0.05f, "the test must tell a rotated frame from an unrotated one");
    }

    void missingTexCoord1FallsBackToTheFirstSet()
    {
        const Slot slot{1, {0, 0}, {1, 1}, 0.0f};
        const Image image = distinctTexels(2, 2);
        ModelSpec spec;
        spec.images = {image};
        spec.withUv1 = false;
        spec.material = {{"emissiveTexture", slot.info(0)}, {"emissiveFactor", {1, 1, 1}}};
        const SceneDescription scene = quadScene();
        const Frame f = render(m_files.load(spec), scene);
        QVERIFY(!f.errors.empty() && f.errors[0].find("TEXCOORD_1") != std::string::npos);
        Slot first = slot;
        first.texCoord = 0;
        for (const Probe& p : probes(scene, {{first, 2, 2}}))
            QVERIFY2(maxAbs(f.at(p), srgbTexel(image.at(p.texels[0]))) <= srgbTolerance(f.at(p), glm::vec3(1.0f)),
                     str(f.at(p)));
    }

    void texturedQuadMatchesTheGolden()
    {
        // Every slot textured with trilinear sampling, six-colour environment and the light.
        // Tolerance: RMS 2e-3, max 0.08 over RGB, as the sphere golden (test_scene_golden.cpp): llvmpipe
        // reproduces it exactly, another driver may differ in transcendental precision, MSAA coverage
        // on the silhouette and mip LOD rounding (a trilinear blend weight off by 1/256 moves a texel
        // edge value by < 0.01 here). A 5 degree change of the base colour rotation must fail it.
        const auto build = [&](float baseRotationDegrees) {
            ModelSpec spec;
            spec.nearest = false;
            spec.images = {distinctTexels(8, 8),
                           makeImage(4, 4, [](int x, int y) { return glm::u8vec4(0, 60 + 60 * x, 40 * y, 255); }),
                           makeImage(4, 4, [](int x, int y) { return glm::u8vec4(255 - 50 * ((x + y) % 4), 0, 0, 255); }),
                           makeImage(4, 4, [](int x, int y) {
                               return glm::u8vec4(128 + 60 * (x % 2) - 30 * (y % 2), 128 + 50 * (y % 2), 230, 255);
                           }),
                           makeImage(2, 2, [](int x, int y) { return glm::u8vec4(255 * (x ^ y), 120, 0, 255); })};
            const Slot base{1, {0.1f, 0.2f}, {1.5f, 1.5f}, glm::radians(baseRotationDegrees)};
            spec.material = {{"pbrMetallicRoughness",
                              {{"baseColorTexture", base.info(0)},
                               {"metallicRoughnessTexture", Slot{0, {0, 0}, {2, 2}, 0.0f}.info(1)}}},
                             {"occlusionTexture", Slot{1, {0.5f, 0}, {1, 1}, glm::radians(45.0f)}.info(2)},
                             {"normalTexture", Slot{0, {0, 0}, {2, 2}, glm::radians(60.0f)}.info(3)},
                             {"emissiveTexture", Slot{0, {0, 0}, {3, 3}, 0.0f}.info(4)},
                             {"emissiveFactor", {0.2, 0.2, 0.2}}};
            spec.material["occlusionTexture"]["strength"] = 0.9;
            spec.material["extensions"]["KHR_materials_emissive_strength"] = {{"emissiveStrength", 1.5}};
            return m_files.load(spec);
        };
        SceneDescription scene = litScene();
        scene.camera.pitchDegrees = 15.0f;
        scene.camera.yawDegrees = 20.0f;
        const auto env = makeFaceEnvironment(sixColours());
        const Frame f = render(build(30.0f), scene, env);
        QVERIFY(f.hdr.allFinite());
        QVERIFY2(f.errors.empty(), f.errors.empty() ? "" : f.errors[0].c_str());
        const std::string path = testDataPath("gltf_golden_textured.exr");
        if (qEnvironmentVariableIntValue("LOOKBENCH_UPDATE_GOLDEN") == 1) {
            auto out = OIIO::ImageOutput::create(path);
            OIIO::ImageSpec spec(kSize, kSize, 3, OIIO::TypeDesc::FLOAT);
            QVERIFY(out && out->open(path, spec) && out->write_image(OIIO::TypeDesc::FLOAT, f.hdr.rgb.data()) &&
                    out->close());
            qInfo("updated %s", path.c_str());
            return;
        }
        auto in = OIIO::ImageInput::open(path);
        QVERIFY2(in, qPrintable(QString::fromStdString(path + ": missing golden (run with LOOKBENCH_UPDATE_GOLDEN=1)")));
        QCOMPARE(in->spec().width, kSize);
        QCOMPARE(in->spec().height, kSize);
        std::vector<float> golden(size_t(kSize) * kSize * 3);
        QVERIFY(in->read_image(0, 0, 0, 3, OIIO::TypeDesc::FLOAT, golden.data()));
        const auto difference = [&](const std::vector<float>& a) {
            double rms = 0.0, worst = 0.0;
            for (size_t i = 0; i < a.size(); ++i) {
                const double e = std::abs(double(a[i]) - double(golden[i]));
                rms += e * e;
                worst = std::max(worst, e);
            }
            return std::make_pair(std::sqrt(rms / double(a.size())), worst);
        };
        const auto [rms, worst] = difference(f.hdr.rgb);
        qInfo("golden: RMS %.3g, max abs %.3g", rms, worst);
        QVERIFY2(rms <= 2e-3 && worst <= 0.08, qPrintable(QString("RMS %1 max %2").arg(rms).arg(worst)));
        const auto [changedRms, changedMax] = difference(render(build(35.0f), scene, env).hdr.rgb);
        qInfo("base colour rotated 35 instead of 30 degrees: RMS %.3g, max abs %.3g", changedRms, changedMax);
        QVERIFY(changedRms > 2e-3);
    }
};

QTEST_GUILESS_MAIN(GltfRenderTest)
#include "test_gltf_render.moc"
