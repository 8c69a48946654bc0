#include "editor/document/scene_parts.h"

namespace lookbench::editor {

SceneParts differingParts(const SceneDescription& a, const SceneDescription& b)
{
    SceneParts parts;
    if (!(a.material == b.material))
        parts |= ScenePart::Material;
    if (!(a.environment == b.environment))
        parts |= ScenePart::Environment;
    if (!(a.light == b.light))
        parts |= ScenePart::Light;
    if (!(a.objects == b.objects))
        parts |= ScenePart::Objects;
    if (!(a.camera == b.camera))
        parts |= ScenePart::Camera;
    if (!(a.display == b.display) || !(a.compare == b.compare))
        parts |= ScenePart::Display;
    if (!(a.options == b.options))
        parts |= ScenePart::Options;
    return parts;
}

} // namespace lookbench::editor
