// The bake's texture reuse (IblBaker::recycle and the kept source texture) changes nothing in the
// result: a bake into recycled textures equals, bit for bit, a bake into fresh ones, for a second
// HDRI of the same size and for one of another size.
#include "ibl/ibl_baker.h"
#include "support/test_support.h"

#include <QTest>

#include <cmath>

using namespace lookbench;

namespace {

HdrImage gradientSky(int width, int height, float tint)
{
    return makeHdrImage(width, height, [&](int x, int y) {
        return glm::vec3(0.2f + float(x) / float(width), tint * (1.0f - float(y) / float(height)),
                         (x / 7 + y / 5) % 2 ? 3.0f : 0.1f);
    });
}

std::vector<float> readBack(IblBaker& baker, const EnvironmentMaps& maps)
{
    std::vector<float> all;
    const auto add = [&](GLuint cube, int lod) {
        for (const glm::vec3& p : baker.cubeToLatLong(cube, lod, 32, 16).pixels)
            all.insert(all.end(), {p.r, p.g, p.b});
    };
    for (int lod = 0; lod < 3; ++lod)
        add(maps.environment.id(), lod);
    for (int m = 0; m < maps.prefilterLevels; ++m)
        add(maps.prefiltered.id(), m);
    add(maps.irradiance.id(), 0);
    for (const glm::vec3& c : maps.irradianceSH)
        all.insert(all.end(), {c.r, c.g, c.b});
    return all;
}

} // namespace

class BenchBakeReuseTest : public QObject {
    Q_OBJECT
    std::unique_ptr<HeadlessContext> m_context;
private slots:
    void initTestCase() { m_context = test::requireContext(); }

    void recycledTexturesGiveTheSameBake()
    {
        BakeSettings s;
        s.cubeSize = 64;
        s.prefilterSize = 32;
        const HdrImage first = gradientSky(256, 128, 1.0f);
        const HdrImage second = gradientSky(256, 128, 0.3f);
        const HdrImage wider = gradientSky(1024, 512, 0.6f); // several pixels per cube texel: source mips

        ShaderLibrary freshShaders;
        std::vector<float> expectSecond, expectWider;
        {
            IblBaker fresh(freshShaders);
            expectSecond = readBack(fresh, fresh.bake(second, s));
        }
        {
            IblBaker fresh(freshShaders);
            expectWider = readBack(fresh, fresh.bake(wider, s));
        }

        IblBaker reused(freshShaders);
        EnvironmentMaps a = reused.bake(first, s);
        const GLuint firstEnvironment = a.environment.id();
        reused.recycle(std::move(a));
        QVERIFY(!a.valid());
        EnvironmentMaps b = reused.bake(second, s);
        QCOMPARE(b.environment.id(), firstEnvironment); // it did reuse the texture
        QVERIFY(readBack(reused, b) == expectSecond);
        reused.recycle(std::move(b));
        const EnvironmentMaps c = reused.bake(wider, s);
        QVERIFY(readBack(reused, c) == expectWider);
    }
};

QTEST_GUILESS_MAIN(BenchBakeReuseTest)
#include "test_bench_bake_reuse.moc"
