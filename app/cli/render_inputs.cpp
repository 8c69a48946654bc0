#include "cli/render_inputs.h"

#include "core/data_paths.h"
#include "core/file_names.h"
#include "core/input_file.h"
#include "display/ocio_config.h"
#include "gltf/gltf_loader.h"
#include "material/material_json.h"
#include "scene/camera.h"
#include "scene/look_file.h"
#include "scene/transform.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

namespace lookbench::cli {
namespace {
namespace fs = std::filesystem;

// Places the camera for the chosen geometry: the sphere fills most of the frame, the plane is seen
// from 35 degrees above, a model is framed by its world bounds.
void frameScene(SceneDescription& scene, const ModelData* model, float aspect)
{
    if (model) {
        glm::vec3 lo, hi;
        transformBounds(toMatrix(scene.objects.modelTransform), model->boundsMin, model->boundsMax, &lo, &hi);
        frameBounds(scene.camera, lo, hi, aspect);
    } else if (scene.objects.showPlane) {
        scene.camera.target = scene.objects.planeTransform.position;
        scene.camera.pitchDegrees = 35.0f;
        scene.camera.distance = 3.0f;
    }
}

// "<look>: <key>: " before a file the look named; "" without a look or for a file the options named.
struct Prefix {
    const std::string& look;
    std::string operator()(const char* key, bool fromOptions = false) const
    {
        return look.empty() || fromOptions ? std::string() : look + ": " + key + ": ";
    }
};

// --geometry replaces the objects shown (a look's camera stays as it is). Returns "" or the error.
std::string applyGeometry(const std::string& geometry, bool materialGiven, SceneObjects& objects)
{
    if (geometry == "sphere" || geometry == "plane") {
        objects.showSphere = geometry == "sphere";
        objects.showPlane = geometry == "plane";
        objects.modelPath.clear();
        return {};
    }
    const std::string ext = lowerExtension(geometry);
    if (ext != ".gltf" && ext != ".glb")
        return "--geometry must be sphere, plane or a .gltf/.glb file, got '" + geometry + "'";
    objects.showSphere = false;
    objects.showPlane = false;
    objects.showModel = true;
    objects.modelPath = geometry;
    // A material given (on the command line or by the look) is what the user wants to see on the model.
    objects.applyMaterialToModel = materialGiven;
    return {};
}

} // namespace

std::optional<glm::vec3> parseVector3(const std::string& text)
{
    glm::vec3 v(0.0f);
    std::size_t at = 0;
    for (int i = 0; i < 3; ++i) {
        const std::size_t end = i < 2 ? text.find(',', at) : text.size();
        if (end == std::string::npos)
            return std::nullopt;
        const std::string part = text.substr(at, end - at);
        std::istringstream in(part);
        in.imbue(std::locale::classic());
        double x = 0.0;
        if (part.empty() || !(in >> x) || !(in >> std::ws).eof() || !std::isfinite(x) || std::abs(x) > 1e6)
            return std::nullopt;
        v[i] = float(x);
        at = end + 1;
    }
    return v;
}

void placeGroundPlane(SceneObjects& objects, const ModelData* model)
{
    glm::vec3 lo(-1.0f), hi(1.0f);
    bool any = false;
    const auto grow = [&](const glm::vec3& a, const glm::vec3& b) {
        lo = any ? glm::min(lo, a) : a;
        hi = any ? glm::max(hi, b) : b;
        any = true;
    };
    glm::vec3 a, b;
    if (objects.showSphere) {
        transformBounds(toMatrix(objects.sphereTransform), glm::vec3(-1.0f), glm::vec3(1.0f), &a, &b);
        grow(a, b);
    }
    if (model && objects.showModel) {
        transformBounds(toMatrix(objects.modelTransform), model->boundsMin, model->boundsMax, &a, &b);
        grow(a, b);
    }
    const float size = 8.0f * std::max({hi.x - lo.x, hi.z - lo.z, 1.0f});
    objects.showPlane = true;
    objects.planeTransform = Transform{};
    objects.planeTransform.position = glm::vec3(0.5f * (lo.x + hi.x), lo.y, 0.5f * (lo.z + hi.z));
    objects.planeTransform.scale = glm::vec3(size, 1.0f, size);
}

std::optional<RenderInputs> gatherRenderInputs(const RenderRequest& request, std::string* error)
{
    RenderInputs in;
    SceneDescription& scene = in.scene;
    std::string materialPath, ocioConfigPath;
    if (request.look) {
        const auto doc = loadLook(*request.look, error);
        if (!doc)
            return std::nullopt;
        in.lookPath = *request.look;
        scene = doc->scene;
        materialPath = doc->materialPath;
        ocioConfigPath = doc->ocioConfigPath;
    }
    const Prefix prefix{in.lookPath};
    const bool fromLook = !in.lookPath.empty();
    auto refuse = [&](std::string message) {
        *error = std::move(message);
        return std::nullopt;
    };

    // The options given override the look; without a look they are the scene (with their defaults).
    if (request.exposureEV)
        scene.display.exposureEV = *request.exposureEV;
    if (request.samples)
        scene.options.msaaSamples = *request.samples;
    in.samplesSource = fromLook && !request.samples ? in.lookPath + ": options.msaaSamples" : "--samples";
    if (request.tonemapper)
        scene.display.tonemapper = *request.tonemapper;
    if (request.noLight) {
        scene.light.enabled = false;
        for (PointLight& light : scene.extraLights)
            light.enabled = false;
    }

    // The material: --material, else the look's, else the built-in default.
    if (request.material)
        materialPath = *request.material;
    if (!materialPath.empty()) {
        const std::string at = prefix("material", request.material.has_value());
        const auto doc = loadMaterial(materialPath, error);
        if (!doc)
            return refuse(at + *error);
        if (!doc->missingTextures.empty())
            return refuse(at + materialPath + ": " + describeMissingTexture(doc->missingTextures.front()));
        scene.material = doc->material;
    }

    // The objects: --geometry, else the look's, else the sphere.
    const std::string geometry = request.geometry ? *request.geometry : fromLook ? "" : "sphere";
    if (!geometry.empty()) {
        if (std::string why = applyGeometry(geometry, !materialPath.empty(), scene.objects); !why.empty())
            return refuse(why);
        in.description = geometry;
    } else {
        in.description = "look " + fs::path(in.lookPath).filename().string();
    }
    if (!scene.objects.modelPath.empty()) {
        in.model = loadGltf(scene.objects.modelPath, GltfLoadOptions{}, error);
        if (!in.model)
            return refuse(prefix("objects.modelPath", request.geometry.has_value()) + *error);
        in.notes.insert(in.notes.end(), in.model->warnings.begin(), in.model->warnings.end());
    }
    // A look's camera is used as saved; framing is for scenes made from the options alone (the
    // ground, placed afterwards, is seen from a little higher so it shows around the object).
    if (!fromLook)
        frameScene(scene, in.model ? &*in.model : nullptr, request.aspect);
    if (request.ground) {
        placeGroundPlane(scene.objects, in.model ? &*in.model : nullptr);
        if (!fromLook)
            scene.camera.pitchDegrees = std::max(scene.camera.pitchDegrees, 25.0f);
    }
    if (request.lightPosition) {
        scene.light.position = *request.lightPosition;
        scene.light.enabled = true;
    }
    if (request.shadows)
        scene.light.castsShadows = true;
    if (request.lightSize)
        scene.light.size = *request.lightSize;
    if (request.contactOcclusion)
        scene.options.contactOcclusion = true;
    if (request.shadowCatcher) {
        if (!scene.objects.showPlane)
            return refuse("--shadow-catcher: the scene has no ground plane to catch shadows on (add --ground)");
        scene.objects.shadowCatcher = true;
    }
    if (request.splitSun)
        scene.environment.splitSun = true;
    if (request.sampledSpecular)
        scene.options.sampledSpecular = *request.sampledSpecular;

    // The look's OCIO config, loaded now (its LUTs checked with it).
    if (!ocioConfigPath.empty()) {
        const std::string at = prefix("display.ocioConfig");
        if (const std::string why = checkInputFile(ocioConfigPath, InputKind::OcioConfig); !why.empty())
            return refuse(at + ocioConfigPath + ": " + why);
        in.ocioConfig = OcioConfig::loadFile(ocioConfigPath, error);
        if (!in.ocioConfig)
            return refuse(at + *error);
    }

    // The HDRI: --hdri, else the look's, else the shipped studio.exr ("" in the scene).
    if (request.hdri)
        scene.environment.hdriPath = *request.hdri;
    try {
        in.hdriPath = scene.environment.hdriPath.empty() ? dataFile("hdri/studio.exr").string()
                                                         : scene.environment.hdriPath;
    } catch (const std::exception& e) {
        return refuse(e.what());
    }
    HdrLoadReport report;
    auto hdri = loadHdri(in.hdriPath, &report, error);
    if (!hdri)
        return refuse(prefix("environment.hdriPath", request.hdri.has_value()) + *error);
    in.hdri = std::move(*hdri);
    for (const auto& note : report.notes)
        in.notes.push_back(in.hdriPath + ": " + note);
    return in;
}

} // namespace lookbench::cli
