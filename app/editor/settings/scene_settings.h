#pragma once
// The look-dev settings the editor keeps between runs (QSettings): environment, display, light and
// which objects are shown. The material is not among them: it lives in its JSON file.

#include "scene/scene_description.h"

#include <QSettings>

namespace lookbench::editor {

void saveSceneSettings(QSettings& settings, const SceneDescription& scene);
// Overwrites in `scene` only what the settings hold; values out of range are ignored.
void restoreSceneSettings(const QSettings& settings, SceneDescription& scene);

} // namespace lookbench::editor
