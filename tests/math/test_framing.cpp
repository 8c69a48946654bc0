// scene/framing.h against the analytic projection: frameToFill puts the box at the asked fill
// (measured by projecting its eight corners), centred, with the eye outside the subject, for boxes
// of every shape, views from every side and wide and tall viewports; the ground and the preview
// sphere sit where the editor promises (issue 19).
#include "scene/camera.h"
#include "scene/framing.h"

#include <QTest>

#include <cmath>

using namespace lookbench;

namespace {
bool eyeOutside(const Camera& c, const Box& b)
{
    const glm::vec3 eye = cameraPosition(c);
    const glm::vec3 centre = 0.5f * (b.min + b.max);
    return glm::length(eye - centre) > 0.5f * glm::length(b.max - b.min);
}
} // namespace

class FramingTest : public QObject {
    Q_OBJECT
private slots:
    void fillsTheAskedFractionCentredAndOutside()
    {
        const Box boxes[] = {
            {glm::vec3(-1.0f), glm::vec3(1.0f)},                  // the preview sphere's box
            {{3.0f, 0.0f, -2.0f}, {9.0f, 2.0f, 1.0f}},            // off the origin, wide
            {{-10.0f, -0.25f, -0.25f}, {10.0f, 0.25f, 0.25f}},    // long and thin (2CylinderEngine-like)
            {{-0.01f, 0.0f, -0.01f}, {0.01f, 0.5f, 0.01f}},       // tall and thin
            {{-500.0f, 0.0f, -300.0f}, {500.0f, 80.0f, 300.0f}},  // large
            {{-1.0f, -1.0f, 0.0f}, {1.0f, 1.0f, 0.0f}},           // flat (a quad)
        };
        for (const Box& box : boxes)
            for (float aspect : {16.0f / 9.0f, 0.6f, 1.0f})
                for (float yaw : {0.0f, 37.0f, 90.0f, 200.0f})
                    for (float fill : {0.5f, kFrameFill}) {
                        Camera c;
                        c.yawDegrees = yaw;
                        c.pitchDegrees = 15.0f;
                        c.target = glm::vec3(100.0f); // wherever it was before
                        frameToFill(c, box, aspect, fill);
                        const auto r = projectedBox(c, box, aspect);
                        QVERIFY(r.has_value());
                        const float got = projectedFill(c, box, aspect);
                        const QString where = QString("box %1..%2 aspect %3 yaw %4: fill %5, rect %6 %7 %8 %9")
                                                  .arg(box.min.x).arg(box.max.x).arg(aspect).arg(yaw).arg(got)
                                                  .arg(r->x).arg(r->y).arg(r->z).arg(r->w);
                        // The eye is never inside the subject; where that is the only bound (a long
                        // box seen end-on) the box fills less than asked, never more.
                        QVERIFY2(eyeOutside(c, box), qPrintable(where));
                        QVERIFY2(got <= fill + 0.01f, qPrintable(where));
                        const float radius = 0.5f * glm::length(box.max - box.min);
                        const bool heldBack = c.distance < radius * 1.06f ||
                                              glm::length(cameraPosition(c) - 0.5f * (box.min + box.max)) < radius * 1.06f;
                        if (!heldBack) {
                            // Centred, at the fill asked.
                            QVERIFY2(std::abs(got - fill) < 0.01f, qPrintable(where));
                            QVERIFY2(std::abs(r->x + r->z) < 0.02f && std::abs(r->y + r->w) < 0.02f, qPrintable(where));
                        }
                        // Wholly inside the view.
                        QVERIFY2(r->x > -1.0f && r->z < 1.0f && r->y > -1.0f && r->w < 1.0f, qPrintable(where));
                        QVERIFY(c.nearPlane > 0.0f && c.nearPlane < c.farPlane && std::isfinite(c.farPlane));
                    }
    }

    void degenerateBoxesStayFinite()
    {
        Camera c;
        frameToFill(c, Box{glm::vec3(2.0f), glm::vec3(2.0f)}, 1.5f);
        QVERIFY(std::isfinite(c.distance) && c.distance > 0.0f);
        QVERIFY(std::isfinite(c.target.x) && std::isfinite(c.nearPlane) && std::isfinite(c.farPlane));
        frameToFill(c, Box{glm::vec3(-1.0f), glm::vec3(1.0f)}, 0.0f, 2.0f); // aspect 0 and fill > 1 are clamped
        QVERIFY(std::isfinite(c.distance) && c.distance > 0.0f);
    }

    void subjectsAreSphereAndModelNotTheGround()
    {
        SceneObjects o;
        o.showPlane = true;
        const Box model{{3.0f, 0.0f, -1.0f}, {5.0f, 1.0f, 1.0f}};
        o.showSphere = false;
        auto b = subjectBounds(o, model);
        QVERIFY(b && b->min == model.min && b->max == model.max);
        o.showSphere = true;
        b = subjectBounds(o, model);
        QVERIFY(b && b->min == glm::vec3(-1.0f, -1.0f, -1.0f) && b->max == glm::vec3(5.0f, 1.0f, 1.0f));
        o.showSphere = false;
        o.showModel = false;
        b = subjectBounds(o, model); // only the ground is left: it is the subject then
        QVERIFY(b && std::abs(b->max.x - 1.5f) < 1e-5f && std::abs(b->min.y + 1.0f) < 1e-5f); // the 1 x 1 mesh scaled by 3
        o.showPlane = false;
        QVERIFY(!subjectBounds(o, model));
    }

    void groundUnderAndSphereBeside()
    {
        const Box model{{3.0f, 0.5f, -2.0f}, {9.0f, 2.5f, 1.0f}};
        const Transform sphere = sphereBeside(model);
        const Box s = sphereBox(sphere);
        // A quarter of the largest dimension (6) as radius, resting on the model's floor, clear of it.
        QCOMPARE(sphere.scale, glm::vec3(1.5f));
        QVERIFY(std::abs(s.min.y - model.min.y) < 1e-5f);
        QVERIFY(s.min.x > model.max.x);
        const Transform ground = groundUnder(model, s);
        QCOMPARE(ground.position.y, model.min.y);
        QCOMPARE(ground.position.x, 6.0f);
        QCOMPARE(ground.position.z, -0.5f);
        QVERIFY(ground.scale.x == ground.scale.z && ground.scale.x >= kGroundFootprints * 3.0f);
        // The plane mesh spans [-0.5, 0.5] scaled: it holds the footprint and the sphere.
        const glm::vec3 half = 0.5f * ground.scale;
        QVERIFY(ground.position.x + half.x > s.max.x && ground.position.x - half.x < model.min.x);
        QVERIFY(ground.position.z + half.z > model.max.z && ground.position.z - half.z < model.min.z);
        // A sphere far to one side widens the plane to hold it.
        const Box far{{40.0f, 0.0f, 0.0f}, {42.0f, 2.0f, 2.0f}};
        const Transform wide = groundUnder(model, far);
        QVERIFY(wide.position.x + 0.5f * wide.scale.x > far.max.x);
    }

    void defaultViewShowsTheSphereOnTheGroundWithRoom()
    {
        const SceneObjects o;
        const Box sphere = sphereBox(o.sphereTransform);
        // The sphere rests on the default ground plane.
        QCOMPARE(sphere.min.y, o.planeTransform.position.y);
        const Camera c = defaultEditorCamera();
        for (float aspect : {16.0f / 9.0f, 1.2f}) {
            const auto r = projectedBox(c, sphere, aspect);
            QVERIFY(r && r->x > -0.9f && r->z < 0.9f && r->y > -0.9f && r->w < 0.9f);
            QVERIFY(projectedFill(c, sphere, aspect) > 0.45f);
        }
        QVERIFY(eyeOutside(c, sphere));
        // The near plane clips none of the ground in front of the sphere.
        const glm::vec3 eye = cameraPosition(c);
        const glm::vec3 frontEdge(0.0f, o.planeTransform.position.y, o.planeTransform.scale.z);
        QVERIFY(glm::length(frontEdge - eye) > c.nearPlane * 2.0f);
    }
};

QTEST_APPLESS_MAIN(FramingTest)
#include "test_framing.moc"
