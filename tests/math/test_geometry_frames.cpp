// Vertex normals (area- and angle-weighted) and MikkTSpace-equivalent tangents: hand-computed
// values, glTF's bitangent convention, mirrored UVs split, and no NaN from degenerate input.
#include "geometry/normals.h"
#include "geometry/tangents.h"

#include <glm/gtc/constants.hpp>

#include "support/test_support.h"

#include <QTest>

#include <cmath>

using namespace lookbench;
using lookbench::test::near;

namespace {

MeshData mesh(const std::vector<glm::vec3>& positions, const std::vector<glm::vec2>& uvs,
              const std::vector<std::uint32_t>& indices)
{
    MeshData m;
    for (size_t i = 0; i < positions.size(); ++i) {
        Vertex v;
        v.position = positions[i];
        v.uv0 = i < uvs.size() ? uvs[i] : glm::vec2(0.0f);
        m.vertices.push_back(v);
    }
    m.indices = indices;
    return m;
}


bool finite(const glm::vec4& v)
{
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z) && std::isfinite(v.w);
}

glm::vec3 bitangent(const Vertex& v)
{
    return glm::cross(v.normal, glm::vec3(v.tangent)) * v.tangent.w;
}

// The test quad of the loader tests: XY plane facing +Z, glTF v = 0 (image top) at y = 1.
MeshData quad()
{
    MeshData m = mesh({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}, {{0, 1}, {1, 1}, {1, 0}, {0, 0}}, {0, 1, 2, 0, 2, 3});
    computeVertexNormals(m);
    return m;
}

} // namespace

class GeometryFramesTest : public QObject {
    Q_OBJECT
private slots:
    void normalsWeightByAreaAndAngle()
    {
        // Vertex 0 is shared by a unit right triangle in XY (area normal (0, 0, 1), corner 90 deg) and a
        // twice larger one in YZ (area normal (-4, 0, 0), corner 90 deg): sum (-4, 0, 1) * pi / 2.
        MeshData m = mesh({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 2, 0}, {0, 0, -2}}, {}, {0, 1, 2, 0, 3, 4});
        computeVertexNormals(m);
        QVERIFY(near(m.vertices[0].normal, glm::normalize(glm::vec3(-4, 0, 1))));
        QVERIFY(near(m.vertices[1].normal, {0, 0, 1}));
        QVERIFY(near(m.vertices[4].normal, {-1, 0, 0}));
        // A 45-degree corner weighs half a 90-degree one of the same area: triangle (0, a, b) with a
        // 45-degree corner at 0 and area 0.5 against the XY triangle above.
        MeshData w = mesh({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 1, 0}, {0, 1, -1}}, {}, {0, 1, 2, 0, 3, 4});
        computeVertexNormals(w);
        // Second triangle: edges (0,1,0) and (0,1,-1): area normal (-1, 0, 0), angle pi/4.
        QVERIFY(near(w.vertices[0].normal, glm::normalize(glm::vec3(-0.5f, 0, 1))));
    }

    void normalsNeverNaN()
    {
        MeshData m = mesh({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {5, 5, 5}}, {}, {0, 1, 2}); // collinear: zero area
        computeVertexNormals(m);
        for (const Vertex& v : m.vertices)
            QCOMPARE(v.normal, glm::vec3(0, 1, 0)); // documented fallback, also for the unused vertex 3
        MeshData big = mesh({{0, 0, 0}, {1e30f, 0, 0}, {0, 1e30f, 0}}, {}, {0, 1, 2});
        computeVertexNormals(big); // the area overflows float; the direction must survive
        QVERIFY(near(big.vertices[0].normal, {0, 1, 0}) || near(big.vertices[0].normal, {0, 0, 1}));
        QVERIFY(std::isfinite(big.vertices[0].normal.x));
    }

    void quadTangentFollowsUAndBitangentPointsToImageTop()
    {
        MeshData m = quad();
        const TangentStats s = generateTangents(m);
        QVERIFY(m.hasTangents);
        QCOMPARE(s.degenerateTriangles, size_t(0));
        QCOMPARE(s.splitVertices, size_t(0));
        QCOMPARE(m.vertices.size(), size_t(4));
        for (const Vertex& v : m.vertices) {
            QCOMPARE(v.tangent, glm::vec4(1, 0, 0, 1));
            QVERIFY(near(bitangent(v), {0, 1, 0})); // image top is +Y: OpenGL normal-map green
        }
    }

    void mirroredUvsFlipTheSign()
    {
        MeshData m = quad();
        for (Vertex& v : m.vertices)
            v.uv0.x = 1.0f - v.uv0.x;
        generateTangents(m);
        for (const Vertex& v : m.vertices) {
            QCOMPARE(v.tangent, glm::vec4(-1, 0, 0, -1));
            QVERIFY(near(bitangent(v), {0, 1, 0})); // still the image's top
        }
    }

    void mirrorSeamSplitsSharedVertices()
    {
        // Two quads side by side sharing the edge x = 1; the right one mirrors u about that edge, as
        // symmetric models do. The two edge vertices serve both orientations: each is split once.
        MeshData m = mesh({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {2, 0, 0}, {2, 1, 0}},
                          {{0, 1}, {1, 1}, {1, 0}, {0, 0}, {0, 1}, {0, 0}}, {0, 1, 2, 0, 2, 3, 1, 4, 5, 1, 5, 2});
        computeVertexNormals(m);
        const TangentStats s = generateTangents(m);
        QCOMPARE(s.splitVertices, size_t(2));
        QCOMPARE(m.vertices.size(), size_t(8));
        for (size_t t = 0; t < 4; ++t)
            for (int k = 0; k < 3; ++k) {
                const Vertex& v = m.vertices[m.indices[3 * t + size_t(k)]];
                QCOMPARE(v.tangent, t < 2 ? glm::vec4(1, 0, 0, 1) : glm::vec4(-1, 0, 0, -1));
            }
    }

    void degenerateUvsAndTrianglesGiveFiniteFrames()
    {
        MeshData m = quad();
        for (Vertex& v : m.vertices)
            v.uv0 = glm::vec2(0.5f); // every triangle has zero UV area
        const TangentStats s = generateTangents(m);
        QCOMPARE(s.degenerateTriangles, size_t(2));
        QCOMPARE(s.fallbackVertices, size_t(4));
        for (const Vertex& v : m.vertices) {
            QVERIFY(finite(v.tangent));
            QVERIFY(std::abs(glm::dot(glm::vec3(v.tangent), v.normal)) < 1e-6f);
            QVERIFY(std::abs(glm::length(glm::vec3(v.tangent)) - 1.0f) < 1e-6f);
        }
        // A zero-area triangle glued to a good quad takes the good frame and changes nothing.
        MeshData g = quad();
        g.vertices.push_back(g.vertices[1]);
        g.vertices.back().uv0 = glm::vec2(7, 7);
        g.indices.insert(g.indices.end(), {1, 2, 4}); // vertex 4 sits on vertex 1: zero area
        generateTangents(g);
        for (size_t i = 0; i < 4; ++i)
            QCOMPARE(g.vertices[i].tangent, glm::vec4(1, 0, 0, 1));
        QVERIFY(finite(g.vertices[4].tangent));
        // NaN in the input never becomes NaN in the output.
        MeshData n = quad();
        n.vertices[0].uv0 = glm::vec2(std::nanf(""), 0.0f);
        n.vertices[3].normal = glm::vec3(0.0f);
        generateTangents(n);
        for (const Vertex& v : n.vertices)
            QVERIFY(finite(v.tangent));
    }

    void duplicatedVerticesShareAFrame()
    {
        // The quad unindexed (6 vertices): MikkTSpace pools equal vertices, so corners 0/3 and 2/4 agree
        // and every vertex gets the exact quad frame.
        MeshData m = quad();
        MeshData flat;
        for (std::uint32_t i : m.indices) {
            flat.indices.push_back(std::uint32_t(flat.vertices.size()));
            flat.vertices.push_back(m.vertices[i]);
        }
        // Skew one corner's UV so the two triangles' face tangents differ; pooled vertices average them.
        for (Vertex& v : flat.vertices)
            if (v.position == glm::vec3(1, 1, 0))
                v.uv0 = glm::vec2(1.2f, 0.0f);
        generateTangents(flat);
        QCOMPARE(flat.vertices[0].tangent, flat.vertices[3].tangent);
        QCOMPARE(flat.vertices[2].tangent, flat.vertices[4].tangent);
    }

    void sphereTangentsFollowTheParameterisation()
    {
        // UV sphere, u = phi / 2 pi, v = theta / pi (v = 0 at the north pole, as images are stored).
        const int nu = 64, nv = 32;
        MeshData m;
        for (int i = 0; i <= nv; ++i)
            for (int j = 0; j <= nu; ++j) {
                const float u = float(j) / nu, v = float(i) / nv;
                const float phi = glm::two_pi<float>() * u, theta = glm::pi<float>() * v;
                Vertex vert;
                vert.position = glm::vec3(std::sin(theta) * std::cos(phi), std::cos(theta), -std::sin(theta) * std::sin(phi));
                vert.normal = vert.position;
                vert.uv0 = glm::vec2(u, v);
                m.vertices.push_back(vert);
            }
        for (int i = 0; i < nv; ++i)
            for (int j = 0; j < nu; ++j) {
                const std::uint32_t a = std::uint32_t(i * (nu + 1) + j), b = a + 1, c = a + std::uint32_t(nu + 1),
                                    d = c + 1;
                m.indices.insert(m.indices.end(), {a, c, d, a, d, b}); // counter-clockwise seen from outside
            }
        generateTangents(m);
        double worst = 1.0;
        for (int i = 2; i <= nv - 2; ++i) // the poles' frames are arbitrary by nature
            for (int j = 0; j <= nu; ++j) {
                const Vertex& v = m.vertices[size_t(i * (nu + 1) + j)];
                const float phi = glm::two_pi<float>() * float(j) / nu;
                const glm::vec3 dPdu = glm::vec3(-std::sin(phi), 0.0f, -std::cos(phi)); // unit, up to sin(theta)
                worst = std::min(worst, double(glm::dot(glm::vec3(v.tangent), dPdu)));
                QCOMPARE(v.tangent.w, 1.0f);
                QVERIFY(std::abs(glm::dot(glm::vec3(v.tangent), v.normal)) < 1e-5f);
                // The bitangent points toward decreasing v: north.
                QVERIFY(bitangent(v).y > 0.0f);
            }
        // Vertices on the u seam see triangles on one side only, so their tangent is the chord of half a
        // segment: at most pi / 64 off the analytic direction, cos(pi / 64) = 0.998795.
        QVERIFY2(worst > 0.99879, qPrintable(QString::number(worst)));
    }
};

QTEST_GUILESS_MAIN(GeometryFramesTest)
#include "test_geometry_frames.moc"
