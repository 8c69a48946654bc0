#include "editor/settings/scene_settings.h"

#include <QFileInfo>

#include <cmath>

namespace lookbench::editor {
namespace {

QString vec3String(const glm::vec3& c)
{
    return QStringLiteral("%1 %2 %3").arg(double(c.r)).arg(double(c.g)).arg(double(c.b));
}

bool parseColor(const QVariant& v, glm::vec3* out)
{
    const QStringList parts = v.toString().split(' ', Qt::SkipEmptyParts);
    if (parts.size() != 3)
        return false;
    glm::vec3 c;
    for (int i = 0; i < 3; ++i) {
        bool ok = false;
        c[i] = parts[i].toFloat(&ok);
        if (!ok || !std::isfinite(c[i]) || c[i] < 0.0f)
            return false;
    }
    *out = c;
    return true;
}

void readFloat(const QSettings& s, const char* key, float lo, float hi, float* out)
{
    if (!s.contains(key))
        return;
    bool ok = false;
    const float v = s.value(key).toFloat(&ok);
    if (ok && std::isfinite(v) && v >= lo && v <= hi)
        *out = v;
}

template <typename Enum>
void readEnum(const QSettings& s, const char* key, int count, Enum* out)
{
    if (!s.contains(key))
        return;
    bool ok = false;
    const int v = s.value(key).toInt(&ok);
    if (ok && v >= 0 && v < count)
        *out = Enum(v);
}

} // namespace

void saveSceneSettings(QSettings& s, const SceneDescription& scene)
{
    const auto& env = scene.environment;
    s.setValue("environment/hdri", QString::fromStdString(env.hdriPath));
    s.setValue("environment/rotation", env.rotationDegrees);
    s.setValue("environment/exposure", env.exposureEV);
    s.setValue("environment/intensity", env.intensity);
    s.setValue("environment/background", int(env.background));
    s.setValue("environment/blur", env.backgroundBlurRoughness);
    s.setValue("environment/backgroundColor", vec3String(env.backgroundColor));
    const auto& d = scene.display;
    s.setValue("display/exposure", d.exposureEV);
    s.setValue("display/tonemapper", int(d.tonemapper));
    s.setValue("display/encoding", int(d.encoding));
    s.setValue("display/gamma", d.gamma);
    s.setValue("display/ocioDisplay", QString::fromStdString(d.ocioDisplay));
    s.setValue("display/ocioView", QString::fromStdString(d.ocioView));
    s.setValue("display/ocioLook", QString::fromStdString(d.ocioLook));
    const auto& l = scene.light;
    s.setValue("light/enabled", l.enabled);
    s.setValue("light/position", vec3String(l.position));
    s.setValue("light/color", vec3String(l.color));
    s.setValue("light/intensity", l.intensity);
    s.setValue("objects/sphere", scene.objects.showSphere);
    s.setValue("objects/plane", scene.objects.showPlane);
    s.setValue("camera/fov", scene.camera.fovYDegrees);
    s.sync();
}

void restoreSceneSettings(const QSettings& s, SceneDescription& scene)
{
    auto& env = scene.environment;
    // A remembered HDRI that has since been deleted falls back to the built-in default.
    const QString hdri = s.value("environment/hdri").toString();
    if (!hdri.isEmpty() && QFileInfo::exists(hdri))
        env.hdriPath = hdri.toStdString();
    readFloat(s, "environment/rotation", -360.0f, 360.0f, &env.rotationDegrees);
    readFloat(s, "environment/exposure", -20.0f, 20.0f, &env.exposureEV);
    readFloat(s, "environment/intensity", 0.0f, 1000.0f, &env.intensity);
    readEnum(s, "environment/background", 3, &env.background);
    readFloat(s, "environment/blur", 0.0f, 1.0f, &env.backgroundBlurRoughness);
    parseColor(s.value("environment/backgroundColor"), &env.backgroundColor);
    auto& d = scene.display;
    readFloat(s, "display/exposure", -20.0f, 20.0f, &d.exposureEV);
    readEnum(s, "display/tonemapper", int(Tonemapper::Hable) + 1, &d.tonemapper);
    readEnum(s, "display/encoding", int(DisplayEncoding::Ocio) + 1, &d.encoding);
    readFloat(s, "display/gamma", 0.5f, 5.0f, &d.gamma);
    d.ocioDisplay = s.value("display/ocioDisplay", QString::fromStdString(d.ocioDisplay)).toString().toStdString();
    d.ocioView = s.value("display/ocioView", QString::fromStdString(d.ocioView)).toString().toStdString();
    d.ocioLook = s.value("display/ocioLook", QString::fromStdString(d.ocioLook)).toString().toStdString();
    auto& l = scene.light;
    l.enabled = s.value("light/enabled", l.enabled).toBool();
    const QStringList p = s.value("light/position").toString().split(' ', Qt::SkipEmptyParts);
    if (p.size() == 3) {
        bool ok[3] = {};
        const glm::vec3 v(p[0].toFloat(&ok[0]), p[1].toFloat(&ok[1]), p[2].toFloat(&ok[2]));
        if (ok[0] && ok[1] && ok[2] && std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z))
            l.position = v;
    }
    parseColor(s.value("light/color"), &l.color);
    readFloat(s, "light/intensity", 0.0f, 1e6f, &l.intensity);
    scene.objects.showSphere = s.value("objects/sphere", scene.objects.showSphere).toBool();
    scene.objects.showPlane = s.value("objects/plane", scene.objects.showPlane).toBool();
    readFloat(s, "camera/fov", 5.0f, 120.0f, &scene.camera.fovYDegrees);
}

} // namespace lookbench::editor
