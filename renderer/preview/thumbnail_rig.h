#pragma once
// The fixed reference rig every preset thumbnail is rendered under, so thumbnails are comparable with
// each other and from run to run: the shipped studio.exr, one camera, EV 0, PBR Neutral, sRGB, the
// unit sphere on a mid-grey background, no point light (the HDRI alone lights it, so no gizmo).
// The CLI (`lookbench thumbnails`), the editor's preset dock and the golden tests all use this rig.

#include "ibl/ibl_baker.h"
#include "scene/scene_description.h"

#include <string>

namespace lookbench {

struct ThumbnailRig {
    std::string hdri = "hdri/studio.exr"; // a data file (core/data_paths.h), or an absolute path
    Camera camera = defaultCamera();
    float exposureEV = 0.0f;
    Tonemapper tonemapper = Tonemapper::PbrNeutral;
    // Scene-linear 0.18 (middle grey): neutral against every preset, and unlike the sharp environment
    // it does not compete with the sphere at 64 px.
    glm::vec3 background{0.18f};
    int msaaSamples = 4;
    // A smaller bake than the editor's: the largest thumbnail shows the sphere's mirror reflection at
    // a few hundred pixels, which the 64-texel prefilter mip 0 still resolves; it bakes in a fraction
    // of the time on llvmpipe.
    BakeSettings bake = defaultBake();

    // Changing any of the above must change this, so caches keyed on it are invalidated.
    static constexpr const char* kVersion = "thumbnail-rig-1";

    static Camera defaultCamera()
    {
        Camera c;
        c.distance = 3.1f;     // the unit sphere fills ~85% of the frame height at 40 degrees
        c.pitchDegrees = 15.0f; // a little from above, as a swatch on a table is seen
        c.yawDegrees = 0.0f;
        c.fovYDegrees = 40.0f;
        return c;
    }
    static BakeSettings defaultBake()
    {
        BakeSettings b;
        b.cubeSize = 128;
        b.prefilterSize = 64;
        return b;
    }
};

// The scene the rig renders `material` in (sphere only, display settings as above).
SceneDescription thumbnailScene(const ThumbnailRig& rig, const Material& material);

} // namespace lookbench
