#pragma once
// Which parts of a SceneDescription an edit touched, so listeners refresh only what changed
// (a material edit never re-bakes the environment, a camera move never refreshes the panels).

#include "scene/scene_description.h"

#include <QFlags>

namespace lookbench::editor {

enum class ScenePart : unsigned {
    Material = 1u << 0,
    Environment = 1u << 1,
    Light = 1u << 2,
    Objects = 1u << 3,
    Camera = 1u << 4,
    Display = 1u << 5,
    Options = 1u << 6,
};
Q_DECLARE_FLAGS(SceneParts, ScenePart)
Q_DECLARE_OPERATORS_FOR_FLAGS(SceneParts)

constexpr SceneParts kAllSceneParts = SceneParts(0x7f);

// The parts in which `a` and `b` differ.
SceneParts differingParts(const SceneDescription& a, const SceneDescription& b);

} // namespace lookbench::editor
