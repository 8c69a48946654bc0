// KHR_materials_volume on the GPU against the CPU reference (math/volume_transmission.h,
// docs/lobe-volume.md): Beer-Lambert absorption of the transmitted light, the refracted lookup toward
// the exit point, the white furnace with transmission and volume, and the permutation bits.
#include "material/material_lobes.h"
#include "math/volume_transmission.h"
#include "render/frame_uniforms.h"
#include "render/material_gpu.h"
#include "render/reference_renderer.h"
#include "support/headless_renderer.h"
#include "support/test_environments.h"
#include "support/test_scenes.h"
#include "support/test_support.h"

#include <QTest>

#include <glm/gtx/component_wise.hpp>

#include <algorithm>
#include <cmath>

using namespace lookbench;
using namespace lookbench::test;

namespace {
constexpr int kSize = 64;
// The furnace's bound above 1, as the lobes' (test_lobes_furnace.cpp): RGBA16F rounding and fp32 shading.
constexpr float kFurnaceTolerance = 5e-3f;
// Attenuation measured as (p_c - p_black) / (p_white - p_black): three RGBA16F values of about 1
// (2^-11 relative each) over a difference of about 0.96, so ~3e-3; 5e-3 still catches an exponent
// off by 10 % (the smallest channel moves by 0.013 and more).
constexpr float kAttenuationTolerance = 5e-3f;

// Pixels inside 0.9 of the sphere's disc (the bare scene frames the unit sphere at a quarter of the frame).
template <class F>
void forSphere(const HdrFrame& f, F&& visit)
{
    const float r = 0.9f * 0.25f * float(std::min(f.width, f.height));
    for (int y = 0; y < f.height; ++y)
        for (int x = 0; x < f.width; ++x) {
            const float dx = float(x) + 0.5f - 0.5f * float(f.width), dy = float(y) + 0.5f - 0.5f * float(f.height);
            if (dx * dx + dy * dy <= r * r)
                visit(x, y, f.at(x, y));
        }
}

SceneDescription glassScene(float roughness)
{
    SceneDescription scene = bareScene();
    Material& m = scene.material;
    m.baseColor = glm::vec3(1.0f);
    m.metallic = 0.0f;
    m.roughness = roughness;
    m.transmission = 1.0f;
    m.thickness = 0.5f;
    m.attenuationDistance = 0.25f;
    scene.options.multiScatter = true;
    return scene;
}

std::string keyOf(const Material& m, bool thicknessMap = false)
{
    render::MaterialTextures t;
    if (thicknessMap)
        t.ids[size_t(TextureSlot::Thickness)] = 1;
    ShaderKey scene;
    scene.set(ShaderFeature::UseIbl);
    return render::materialKey(scene, m, t).toString();
}

// The cube face a world direction falls on (+X, -X, +Y, -Y, +Z, -Z) and how far it is from an edge
// (the dominant component minus the next one).
int faceOf(const glm::dvec3& d, double* margin)
{
    const glm::dvec3 a = glm::abs(d);
    const int axis = a.x >= a.y && a.x >= a.z ? 0 : (a.y >= a.z ? 1 : 2);
    double next = 0.0;
    for (int i = 0; i < 3; ++i)
        if (i != axis)
            next = std::max(next, a[i]);
    *margin = a[axis] - next;
    return 2 * axis + (d[axis] < 0.0 ? 1 : 0);
}
} // namespace

class VolumeTransmissionTest : public QObject {
    Q_OBJECT
    std::unique_ptr<HeadlessContext> m_context;

private slots:
    void initTestCase() { m_context = requireContext(); }

    // In a constant environment the lookup's direction does not matter: what volume changes is the
    // transmitted light times the transmittance. Three frames (attenuation colour c, white and black,
    // where T = 1 and T ~ 1e-12) give T per pixel and channel as (p_c - p_0) / (p_1 - p_0), which
    // must be the CPU's c^(thickness / distance).
    void beerLambertMatchesTheCpu()
    {
        HeadlessRenderer gpu(makeConstantEnvironment(glm::vec3(1.0f)));
        SceneDescription scene = glassScene(0.5f);
        const glm::vec3 colour(0.2f, 0.5f, 0.9f);
        scene.material.attenuationColor = colour;
        const HdrFrame tinted = gpu.renderHdr(scene, kSize, kSize);
        QVERIFY2(gpu.renderer.lastFrame().shaderKey.find("MATERIAL_VOLUME") != std::string::npos,
                 gpu.renderer.lastFrame().shaderKey.c_str());
        scene.material.attenuationColor = glm::vec3(1.0f);
        const HdrFrame clear = gpu.renderHdr(scene, kSize, kSize);
        scene.material.attenuationColor = glm::vec3(0.0f);
        const HdrFrame opaque = gpu.renderHdr(scene, kSize, kSize);
        const glm::dvec3 sigma = volume::absorptionCoefficient(glm::dvec3(colour), 0.25);
        const glm::dvec3 expected = volume::volumeTransmittance(sigma, 0.5); // the sphere's scale is 1
        QVERIFY(std::abs(expected.r - 0.04) < 1e-6 && std::abs(expected.b - 0.81) < 1e-6); // c^2 of float colours
        double worst = 0.0;
        int pixels = 0;
        forSphere(tinted, [&](int x, int y, const glm::vec3& p) {
            const glm::vec3 lo = opaque.at(x, y), hi = clear.at(x, y);
            for (int c = 0; c < 3; ++c) {
                const double measured = double(p[c] - lo[c]) / double(hi[c] - lo[c]);
                worst = std::max(worst, std::abs(measured - expected[c]));
            }
            ++pixels;
        });
        qInfo("Beer-Lambert over %d pixels: worst |T_gpu - T_cpu| = %.2e (tolerance %.0e)", pixels, worst,
              double(kAttenuationTolerance));
        QVERIFY(pixels > 100);
        QVERIFY2(worst <= kAttenuationTolerance, qPrintable(QString::number(worst)));
    }

    // The reference mode applies the same Beer-Lambert factor to its transmitted path: the sphere's
    // mean over three references (colour c, white, black) gives T as above, to within the Monte
    // Carlo noise of the reflected part (64 spp over ~500 pixels; the transmitted estimate of a
    // constant environment is exact).
    void referenceAppliesTheSameAttenuation()
    {
        HeadlessRenderer gpu(makeConstantEnvironment(glm::vec3(1.0f)));
        ReferenceRenderer reference(gpu.shaders, gpu.renderer);
        ReferenceSettings settings = reference.settings();
        settings.maxSamplesPerPixel = 64;
        reference.setSettings(settings);
        const auto sphereMean = [&](const glm::vec3& attenuation) {
            SceneDescription scene = glassScene(0.5f);
            scene.options.msaaSamples = 1;
            scene.material.attenuationColor = attenuation;
            while (reference.wantsMoreFrames(scene, kSize, kSize))
                reference.render(scene, RenderTarget{0, kSize, kSize});
            HdrFrame f;
            f.rgb = reference.readReferencePixels(&f.width, &f.height);
            glm::dvec3 sum(0.0);
            int n = 0;
            forSphere(f, [&](int, int, const glm::vec3& p) {
                sum += glm::dvec3(p);
                ++n;
            });
            return sum / double(std::max(n, 1));
        };
        const glm::vec3 colour(0.2f, 0.5f, 0.9f);
        const glm::dvec3 tinted = sphereMean(colour), clear = sphereMean(glm::vec3(1.0f)), opaque = sphereMean(glm::vec3(0.0f));
        const glm::dvec3 expected = volume::volumeTransmittance(volume::absorptionCoefficient(glm::dvec3(colour), 0.25), 0.5);
        const glm::dvec3 measured = (tinted - opaque) / (clear - opaque);
        const double worst = glm::compMax(glm::abs(measured - expected));
        qInfo("reference Beer-Lambert: T = (%.4f, %.4f, %.4f), CPU (%.4f, %.4f, %.4f), worst %.2e", measured.r, measured.g,
              measured.b, expected.r, expected.g, expected.b, worst);
        QVERIFY2(worst <= kAttenuationTolerance, qPrintable(QString::number(worst)));
    }

    // Infinite distance (glTF's default) absorbs nothing: the frame equals the white attenuation's.
    void infiniteDistanceAbsorbsNothing()
    {
        HeadlessRenderer gpu(makeConstantEnvironment(glm::vec3(1.0f)));
        SceneDescription scene = glassScene(0.3f);
        scene.material.attenuationColor = glm::vec3(0.1f, 0.2f, 0.3f);
        scene.material.attenuationDistance = std::numeric_limits<float>::infinity();
        const HdrFrame infinite = gpu.renderHdr(scene, kSize, kSize);
        scene.material.attenuationColor = glm::vec3(1.0f);
        scene.material.attenuationDistance = 1.0f;
        const HdrFrame white = gpu.renderHdr(scene, kSize, kSize);
        QVERIFY(infinite.allFinite());
        float worst = 0.0f;
        forSphere(infinite, [&](int x, int y, const glm::vec3& p) {
            worst = std::max(worst, glm::length(p - white.at(x, y)));
        });
        QCOMPARE(worst, 0.0f);
    }

    // The refracted lookup: in the six-colour cube each pixel shows the face the CPU's exit direction
    // (refract, travel the thickness, look from the eye toward the exit point) falls on, where that
    // differs from the thin-walled direction (refract alone) often enough to tell the two apart.
    void refractionLooksTowardTheExitPoint()
    {
        const FaceColours faces = sixColours();
        HeadlessRenderer gpu(makeFaceEnvironment(faces));
        SceneDescription scene = glassScene(0.0f);
        scene.material.thickness = 2.0f; // the sphere's diameter
        scene.material.attenuationDistance = std::numeric_limits<float>::infinity();
        // Turned so that a cube edge runs 3 degrees off the view axis: the volume's lookups (within 6
        // degrees of it) fall on both sides, and the thin-walled one (bent up to 25 degrees at the rim)
        // crosses it elsewhere.
        scene.environment.rotationDegrees = 42.0f;
        const HdrFrame f = gpu.renderHdr(scene, kSize, kSize);
        const render::FrameUniforms frame = render::makeFrameUniforms(scene, kTestPrefilterLevels, kSize, kSize);
        // The shaders' environmentDirection(): about +Y by the frame's rotation.
        const double cr = frame.environmentRotation[0][0], sr = frame.environmentRotation[2][0];
        const auto environment = [&](const glm::dvec3& d) {
            return glm::dvec3(cr * d.x + sr * d.z, d.y, cr * d.z - sr * d.x);
        };
        const glm::dmat4 inverse = glm::inverse(glm::dmat4(frame.viewProjection));
        const glm::dvec3 eye(frame.cameraPosition);
        int checked = 0, agree = 0, differFromThin = 0;
        // Every pixel whose ray meets the unit sphere away from its silhouette (the whole disc: the
        // refraction bends most toward the rim).
        for (int y = 0; y < f.height; ++y)
            for (int x = 0; x < f.width; ++x) {
            const glm::vec3 p = f.at(x, y);
            const glm::dvec4 ndc((double(x) + 0.5) / kSize * 2.0 - 1.0, 1.0 - (double(y) + 0.5) / kSize * 2.0, 1.0, 1.0);
            const glm::dvec4 far = inverse * ndc;
            const glm::dvec3 dir = glm::normalize(glm::dvec3(far) / far.w - eye);
            // The unit sphere at the origin: the nearer root of |eye + t dir| = 1.
            const double b = glm::dot(eye, dir), c = glm::dot(eye, eye) - 1.0, disc = b * b - c;
            if (disc <= 0.05)
                continue;
            const glm::dvec3 position = eye + (-b - std::sqrt(disc)) * dir;
            const glm::dvec3 N = glm::normalize(position), V = -dir;
            const volume::VolumeLookup lookup =
                volume::volumeTransmissionLookup(position, N, V, eye, 1.5, 2.0, glm::dvec3(1.0), glm::dvec3(0.0));
            double margin = 0.0, thinMargin = 0.0;
            const int face = faceOf(environment(lookup.direction), &margin);
            const int thinFace = faceOf(environment(glm::refract(-V, N, 1.0 / 1.5)), &thinMargin);
            if (margin < 0.05)
                continue; // near a cube edge the filtered lookup mixes two faces
            int nearest = 0;
            for (int i = 1; i < 6; ++i)
                if (glm::length(p - faces[size_t(i)]) < glm::length(p - faces[size_t(nearest)]))
                    nearest = i;
            ++checked;
            agree += nearest == face;
            differFromThin += thinFace != face && thinMargin >= 0.05;
        }
        qInfo("refracted lookup: %d of %d pixels show the CPU's face; %d of them differ from the thin-walled face",
              agree, checked, differFromThin);
        QVERIFY(checked > 100);
        QVERIFY(differFromThin > checked / 10);
        QVERIFY2(agree >= checked * 95 / 100, qPrintable(QString("%1 of %2").arg(agree).arg(checked)));
    }

    // White furnace with transmission and volume: white attenuation loses nothing the thin surface
    // does not, and absorption only ever takes energy away.
    void whiteFurnaceWithVolume_data()
    {
        QTest::addColumn<float>("roughness");
        for (float r : {0.0f, 0.25f, 0.5f, 0.75f, 1.0f})
            QTest::addRow("r=%.2f", double(r)) << r;
    }
    void whiteFurnaceWithVolume()
    {
        QFETCH(float, roughness);
        HeadlessRenderer gpu(makeConstantEnvironment(glm::vec3(1.0f)));
        SceneDescription scene = glassScene(roughness);
        scene.material.attenuationColor = glm::vec3(1.0f);
        const HdrFrame white = gpu.renderHdr(scene, kSize, kSize);
        scene.material.attenuationColor = glm::vec3(0.6f, 0.8f, 0.3f);
        const HdrFrame tinted = gpu.renderHdr(scene, kSize, kSize);
        float lo = 1e9f, hi = -1e9f, gained = -1e9f;
        forSphere(white, [&](int x, int y, const glm::vec3& p) {
            for (int c = 0; c < 3; ++c) {
                lo = std::min(lo, p[c]);
                hi = std::max(hi, p[c]);
                gained = std::max(gained, tinted.at(x, y)[c] - p[c]);
            }
        });
        qInfo("volume furnace r=%.2f: white attenuation [%.5f, %.5f]; tinted minus white at most %.2e", double(roughness),
              double(lo), double(hi), double(gained));
        QVERIFY2(lo >= 0.8f && hi <= 1.0f + kFurnaceTolerance, qPrintable(QString("%1 %2").arg(lo).arg(hi)));
        QVERIFY(gained <= 1e-3f); // RGBA16F rounding at most
    }

    // MATERIAL_VOLUME only with transmission and a thickness; its map's bit only with it.
    void keyBitsFollowTheMaterial()
    {
        Material m;
        const std::string plain = keyOf(m);
        m.thickness = 1.0f;
        m.attenuationColor = glm::vec3(0.5f);
        m.attenuationDistance = 1.0f;
        QCOMPARE(keyOf(m), plain); // no transmission: no volume
        QCOMPARE(keyOf(m, true), plain);
        m.transmission = 1.0f;
        QVERIFY(volumeOn(m));
        QCOMPARE(keyOf(m), std::string("USE_IBL|MATERIAL_TRANSMISSION|MATERIAL_VOLUME"));
        QCOMPARE(keyOf(m, true), std::string("USE_IBL|MATERIAL_TRANSMISSION|MATERIAL_VOLUME|HAS_THICKNESS_MAP"));
        m.thickness = 0.0f; // thin-walled
        QCOMPARE(keyOf(m, true), std::string("USE_IBL|MATERIAL_TRANSMISSION"));
    }
};

QTEST_GUILESS_MAIN(VolumeTransmissionTest)
#include "test_volume_transmission.moc"
