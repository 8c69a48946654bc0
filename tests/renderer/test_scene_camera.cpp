// Orbit camera, transforms and primitives: the plain math the editor's viewport drives (no GL).
#include "geometry/primitives.h"
#include "scene/camera.h"
#include "scene/transform.h"

#include "support/test_support.h"

#include <QTest>

#include <cmath>

using namespace lookbench;
using lookbench::test::near;
using lookbench::test::str;

class SceneCameraTest : public QObject {
    Q_OBJECT
private slots:
    void yawZeroLooksFromPlusZ()
    {
        Camera c;
        c.pitchDegrees = 0.0f;
        c.distance = 5.0f;
        QVERIFY2(near(cameraPosition(c), glm::vec3(0, 0, 5), 1e-5f), str(cameraPosition(c)));
        c.yawDegrees = 90.0f;
        QVERIFY2(near(cameraPosition(c), glm::vec3(5, 0, 0), 1e-5f), str(cameraPosition(c)));
        c.yawDegrees = 0.0f;
        c.pitchDegrees = 30.0f; // positive pitch: above, looking down
        QVERIFY(cameraPosition(c).y > 0.0f);
        // The target projects to the centre of the view.
        const glm::vec4 clip = projectionMatrix(c, 1.5f) * viewMatrix(c) * glm::vec4(c.target, 1.0f);
        QVERIFY(std::abs(clip.x / clip.w) < 1e-6f && std::abs(clip.y / clip.w) < 1e-6f);
    }

    void orbitClampsPitch()
    {
        Camera c;
        orbit(c, 30.0f, 200.0f);
        QCOMPARE(c.pitchDegrees, 89.0f);
        QCOMPARE(c.yawDegrees, 30.0f);
        orbit(c, 0.0f, -500.0f);
        QCOMPARE(c.pitchDegrees, -89.0f);
    }

    void panKeepsTheViewDirection()
    {
        Camera c;
        const glm::vec3 forward = glm::normalize(c.target - cameraPosition(c));
        pan(c, 0.1f, 0.0f, 1.0f);
        QVERIFY(glm::length(c.target) > 0.0f);
        QVERIFY(std::abs(glm::dot(c.target, forward)) < 1e-5f); // moved in the view plane only
        // Dragging right moves the scene right: the target goes left (-X at yaw 0).
        QVERIFY(c.target.x < 0.0f);
    }

    void frameBoundsFitsEveryCorner()
    {
        const glm::vec3 lo(-3.0f, 0.0f, -1.0f), hi(5.0f, 2.0f, 4.0f);
        for (float aspect : {0.5f, 1.0f, 2.0f}) {
            Camera c;
            c.yawDegrees = 37.0f;
            c.pitchDegrees = 20.0f;
            frameBounds(c, lo, hi, aspect);
            const glm::mat4 vp = projectionMatrix(c, aspect) * viewMatrix(c);
            for (int i = 0; i < 8; ++i) {
                const glm::vec3 p(i & 1 ? hi.x : lo.x, i & 2 ? hi.y : lo.y, i & 4 ? hi.z : lo.z);
                const glm::vec4 clip = vp * glm::vec4(p, 1.0f);
                QVERIFY(clip.w > 0.0f);
                const glm::vec3 ndc = glm::vec3(clip) / clip.w;
                QVERIFY2(std::abs(ndc.x) <= 1.0f && std::abs(ndc.y) <= 1.0f && std::abs(ndc.z) <= 1.0f, str(ndc));
            }
        }
    }

    void transformRotatesZThenYThenX()
    {
        Transform t;
        t.rotationDegrees = glm::vec3(0.0f, 90.0f, 0.0f);
        QVERIFY(near(glm::vec3(toMatrix(t) * glm::vec4(1, 0, 0, 0)), glm::vec3(0, 0, -1), 1e-5f));
        // Z first: +X -> +Y (Z 90), then X 90 takes +Y to +Z.
        t.rotationDegrees = glm::vec3(90.0f, 0.0f, 90.0f);
        QVERIFY2(near(glm::vec3(toMatrix(t) * glm::vec4(1, 0, 0, 0)), glm::vec3(0, 0, 1), 1e-5f),
                 str(glm::vec3(toMatrix(t) * glm::vec4(1, 0, 0, 0))));
        t = Transform{glm::vec3(1, 2, 3), glm::vec3(0.0f), glm::vec3(2.0f, 1.0f, 1.0f)};
        QVERIFY(near(glm::vec3(toMatrix(t) * glm::vec4(1, 1, 1, 1)), glm::vec3(3, 3, 4), 1e-5f));
        // Normals under non-uniform scale stay perpendicular to the surface.
        const glm::mat3 n = normalMatrix(toMatrix(t));
        QVERIFY(near(glm::normalize(n * glm::vec3(1, 1, 0)), glm::normalize(glm::vec3(0.5f, 1.0f, 0.0f)), 1e-5f));
    }

    void sphereFramesAreOrthonormalAndRightHanded()
    {
        const MeshData s = makeUvSphere(1.0f, 16, 8);
        QVERIFY(s.hasTangents);
        for (const Vertex& v : s.vertices) {
            QVERIFY(std::abs(glm::length(v.normal) - 1.0f) < 1e-5f);
            QVERIFY(std::abs(glm::length(glm::vec3(v.tangent)) - 1.0f) < 1e-5f);
            QVERIFY(std::abs(glm::dot(v.normal, glm::vec3(v.tangent))) < 1e-5f);
            QCOMPARE(v.tangent.w, 1.0f);
        }
        // Away from the poles the tangent is dP/du and the bitangent cross(N, T) points toward the
        // north pole, the image's top (v decreasing): finite differences along the grid agree.
        const int cols = 17;
        const Vertex& a = s.vertices[size_t(4 * cols + 3)];
        const Vertex& right = s.vertices[size_t(4 * cols + 4)];
        const Vertex& up = s.vertices[size_t(3 * cols + 3)];
        QVERIFY(glm::dot(right.position - a.position, glm::vec3(a.tangent)) > 0.0f);
        QVERIFY(glm::dot(up.position - a.position, glm::cross(a.normal, glm::vec3(a.tangent))) > 0.0f);
        QVERIFY(up.uv0.y < a.uv0.y);
        // Counter-clockwise from outside: every triangle's geometric normal points away from the centre.
        for (size_t i = 0; i + 2 < s.indices.size(); i += 3) {
            const glm::vec3 p0 = s.vertices[s.indices[i]].position, p1 = s.vertices[s.indices[i + 1]].position,
                            p2 = s.vertices[s.indices[i + 2]].position;
            QVERIFY(glm::dot(glm::cross(p1 - p0, p2 - p0), p0 + p1 + p2) > 0.0f);
        }
    }

    void planeFacesUpWithImageTopAwayFromTheCamera()
    {
        const MeshData p = makeGroundPlane(2, 3.0f);
        QCOMPARE(p.vertices.size(), size_t(9));
        QCOMPARE(p.indices.size(), size_t(24));
        for (size_t i = 0; i + 2 < p.indices.size(); i += 3) {
            const glm::vec3 p0 = p.vertices[p.indices[i]].position, p1 = p.vertices[p.indices[i + 1]].position,
                            p2 = p.vertices[p.indices[i + 2]].position;
            QVERIFY(glm::cross(p1 - p0, p2 - p0).y > 0.0f);
        }
        const Vertex& v = p.vertices[0];
        QVERIFY(near(glm::cross(v.normal, glm::vec3(v.tangent)) * v.tangent.w, glm::vec3(0, 0, -1), 1e-5f));
        QVERIFY(near(glm::vec3(p.vertices.back().uv0, 0.0f), glm::vec3(3.0f, 3.0f, 0.0f), 1e-5f));
    }
};

QTEST_GUILESS_MAIN(SceneCameraTest)
#include "test_scene_camera.moc"
