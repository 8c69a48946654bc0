#pragma once
// What `lookbench render` draws: a saved look (--look) if given, with the options given beside it
// overriding its values, else the options and their defaults. Every file is read and checked here,
// before any GL work; a file a look names is reported with the look and the key that named it.

#include "gltf/model_data.h"
#include "image/hdr_image.h"
#include "scene/scene_description.h"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace lookbench {
class OcioConfig; // display/ocio_config.h
}

namespace lookbench::cli {

// The command line's values, already checked for syntax and range; nullopt: not given.
struct RenderRequest {
    std::optional<std::string> look, material, hdri, geometry;
    std::optional<float> exposureEV;
    std::optional<int> samples;
    std::optional<Tonemapper> tonemapper;
    bool noLight = false;
    // Issue 22: the ground plane under the object (--ground) and the first light's position.
    bool ground = false;
    std::optional<glm::vec3> lightPosition;
    bool shadows = false;             // --shadows: the first light's real-time shadow map
    std::optional<float> lightSize;   // --light-size: its radius for the soft edges
    bool contactOcclusion = false;    // --contact-occlusion
    bool shadowCatcher = false;       // --shadow-catcher: the ground shows only its shadows
    bool splitSun = false;            // --split-sun: the HDRI's sun as a directional light (docs/hdri-sun.md)
    std::optional<bool> sampledSpecular; // --specular sampled / split-sum (RenderOptions::sampledSpecular)
    float aspect = 4.0f / 3.0f; // of the output, for framing a scene that has no look
};

struct RenderInputs {
    SceneDescription scene;
    std::optional<ModelData> model;
    HdrImage hdri;
    std::string hdriPath;       // the file lit with (the shipped studio.exr when nothing names one)
    std::string lookPath;       // "" without --look
    std::shared_ptr<const OcioConfig> ocioConfig; // the look's; nullptr: $OCIO, else the shipped one
    std::string samplesSource;  // where the MSAA count came from, for messages
    std::string description;    // "sphere", "plane", the model file, "look studio.lookbench"
    std::vector<std::string> notes; // what loading changed or warned about, each a line for stderr
};

// "X,Y,Z" as three finite numbers; nullopt when it is not that.
std::optional<glm::vec3> parseVector3(const std::string& text);

// The ground plane for --ground: under the lowest point of what the scene shows (the sphere's
// bottom, the model's world bounds), centred under it and 8 times its horizontal size (at least
// 8 x 8), so the contact shadow and the occluded sky around it fall on the plane.
void placeGroundPlane(SceneObjects& objects, const ModelData* model);

// The scene, model, HDRI and OCIO config to render, or nullopt with *error naming the file at fault
// ("look.lookbench: environment.hdriPath: /x/sky.exr: file not found").
std::optional<RenderInputs> gatherRenderInputs(const RenderRequest& request, std::string* error);

} // namespace lookbench::cli
