#include "preview/thumbnail_rig.h"

namespace lookbench {

SceneDescription thumbnailScene(const ThumbnailRig& rig, const Material& material)
{
    SceneDescription scene;
    scene.material = material;
    scene.light.enabled = false;
    scene.objects.showSphere = true;
    scene.objects.showPlane = false;
    scene.objects.showModel = false;
    scene.camera = rig.camera;
    scene.display = DisplaySettings{};
    scene.display.exposureEV = rig.exposureEV;
    scene.display.tonemapper = rig.tonemapper;
    scene.environment.background = BackgroundMode::SolidColor;
    scene.environment.backgroundColor = rig.background;
    scene.options.msaaSamples = rig.msaaSamples;
    return scene;
}

} // namespace lookbench
