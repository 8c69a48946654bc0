#include "render/draw_list.h"

#include "render/shadow_catcher.h"
#include "scene/frustum.h"
#include "scene/transform.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <limits>

namespace lookbench::render {
namespace {
constexpr float kGizmoRadius = 0.06f;
// HDR value of the gizmo's brightest channel: visible against a bright sky after tonemapping.
constexpr float kGizmoBrightness = 4.0f;

bool lightOn(const PointLight& l)
{
    return l.enabled;
}
} // namespace

const DrawMaterial& DrawSources::material(int index) const
{
    return index >= 0 && size_t(index) < modelMaterials.size() ? modelMaterials[size_t(index)] : defaultMaterial;
}

ShaderKey sceneFeatures(const SceneDescription& scene, bool environmentValid)
{
    ShaderKey k;
    k.set(ShaderFeature::UseIbl, environmentValid);
    k.set(ShaderFeature::UsePunctualLight,
          scene.light.enabled || std::any_of(scene.extraLights.begin(), scene.extraLights.end(), lightOn));
    k.set(ShaderFeature::UseMultiScatter, scene.options.multiScatter);
    k.set(ShaderFeature::UsePointShadows, scene.light.enabled && scene.light.castsShadows);
    k.set(ShaderFeature::UseContactOcclusion, scene.options.contactOcclusion && scene.objects.showSphere);
    return k;
}

int enabledExtraLights(const SceneDescription& scene)
{
    return std::min(int(std::count_if(scene.extraLights.begin(), scene.extraLights.end(), lightOn)),
                    kMaxExtraPointLights);
}

void buildDrawList(const SceneDescription& scene, const FrameUniforms& frame, int width, int height,
                   ShaderKey sceneKey, ShaderKey editedFeatures, const DrawSources& sources, bool coverageBounds,
                   DrawList& list)
{
    list.opaque.clear();
    list.blended.clear();
    list.culled.clear();
    list.shadowCasters.clear();
    list.gizmo.reset();
    ScreenCoverage cover(frame.view, frame.projection, width, height);
    const ShaderKey editedKey = ShaderKey::fromBits(sceneKey.bits() | editedFeatures.bits());

    // Returns the draw's key, also for a draw that culling dropped.
    const auto add = [&](DrawItem item, const MeshBounds& mesh, const glm::mat4& world, bool blend) {
        item.key.set(ShaderFeature::HasVertexTangents, mesh.hasTangents);
        item.object.model = world;
        item.object.normalMatrix = glm::mat4(normalMatrix(world));
        item.frontFaceClockwise = glm::determinant(glm::mat3(world)) < 0.0f;
        if (castsShadow(item) && !item.cullFrontFaces)
            list.shadowCasters.push_back(item);
        const glm::mat4 clipFromLocal = frame.viewProjection * world;
        if (boxOutsideFrustum(clipFromLocal, mesh.boxMin, mesh.boxMax) ||
            sphereOutsideFrustum(clipFromLocal, mesh.sphereCentre, mesh.sphereRadius)) {
            list.culled.push_back(item.key);
            return item.key;
        }
        cover.add(world, mesh.boxMin, mesh.boxMax, mesh.sphereCentre, mesh.sphereRadius);
        const glm::vec3 centre(world * glm::vec4(0.5f * (mesh.boxMin + mesh.boxMax), 1.0f));
        // A shadow catcher lies behind what it catches: first of the blended draws.
        item.blendDistance = item.key.has(ShaderFeature::UseShadowCatcher)
                                 ? std::numeric_limits<float>::max()
                                 : glm::length(centre - glm::vec3(frame.cameraPosition));
        (blend ? list.blended : list.opaque).push_back(item);
        return item.key;
    };
    const auto edited = [&](DrawMesh mesh, int primitive) {
        DrawItem item;
        item.mesh = mesh;
        item.primitive = primitive;
        item.key = editedKey;
        return item;
    };

    // The edited material in alpha mode BLEND (issue 21): its draws join the blended pass, sorted with
    // the model's; the closed sphere shows its inside first (front faces culled, normals flipped), then
    // its outside, so the far wall is seen through the near one.
    const bool editedBlends = editedFeatures.has(ShaderFeature::AlphaBlend);
    list.shownKey = editedKey;
    if (scene.objects.showSphere) {
        const glm::mat4 world = toMatrix(scene.objects.sphereTransform);
        if (editedBlends) {
            DrawItem inside = edited(DrawMesh::Sphere, -1);
            inside.key.set(ShaderFeature::DoubleSided);
            inside.cullFrontFaces = true;
            add(inside, sources.sphere, world, true);
            DrawItem outside = inside;
            outside.cullFrontFaces = false;
            list.shownKey = add(outside, sources.sphere, world, true);
        } else {
            list.shownKey = add(edited(DrawMesh::Sphere, -1), sources.sphere, world, false);
        }
    }
    if (scene.objects.showPlane) {
        // A shadow catcher blends over the sky, first of the blended draws (the ground is behind them).
        const bool catcher = drawsShadowCatcher(scene);
        DrawItem plane = edited(DrawMesh::Plane, -1);
        plane.key.set(ShaderFeature::UseShadowCatcher, catcher);
        // Contact occlusion from a model: the ground reads its baked map (render/ground_occlusion.h).
        plane.key.set(ShaderFeature::UseModelOcclusion,
                      scene.options.contactOcclusion && scene.objects.showModel && sources.model != nullptr);
        const ShaderKey k = add(plane, sources.plane, toMatrix(scene.objects.planeTransform), catcher || editedBlends);
        if (!scene.objects.showSphere)
            list.shownKey = k;
    }
    if (scene.objects.showModel && sources.model) {
        const ModelData& model = *sources.model;
        const glm::mat4 modelMatrix = toMatrix(scene.objects.modelTransform);
        const bool own = !scene.objects.applyMaterialToModel;
        const glm::vec3 eye(frame.cameraPosition);
        const std::vector<int> blendOrder =
            own ? sortBlendInstances(model, glm::vec3(glm::inverse(modelMatrix) * glm::vec4(eye, 1.0f)))
                : std::vector<int>{};
        const auto addInstance = [&](int i, bool blendPass) {
            const ModelInstance& inst = model.instances[size_t(i)];
            const MeshBounds& mesh = sources.primitives[size_t(inst.primitive)];
            const glm::mat4 world = modelMatrix * inst.world;
            if (!own) {
                add(edited(DrawMesh::ModelPrimitive, inst.primitive), mesh, world, editedBlends);
                return;
            }
            const int materialIndex = model.primitives[size_t(inst.primitive)].material;
            const DrawMaterial& mat = sources.material(materialIndex);
            const bool isBlend = mat.alphaMode == AlphaMode::Blend;
            if (isBlend != blendPass)
                return;
            DrawItem item;
            item.mesh = DrawMesh::ModelPrimitive;
            item.primitive = inst.primitive;
            item.modelMaterial = materialIndex;
            item.editedMaterial = false;
            item.key = ShaderKey::fromBits(sceneKey.bits() | mat.features.bits());
            item.key.set(ShaderFeature::AlphaMask, mat.alphaMode == AlphaMode::Mask);
            item.key.set(ShaderFeature::AlphaBlend, isBlend);
            item.key.set(ShaderFeature::DoubleSided, mat.doubleSided);
            item.cullBackFaces = !mat.doubleSided;
            add(item, mesh, world, isBlend);
        };
        for (int i = 0; i < int(model.instances.size()); ++i)
            addInstance(i, false);
        for (int i : blendOrder)
            addInstance(i, true);
    }
    // The model's own blended instances come sorted already; the edited material's join them by distance
    // (stable: the sphere's inside stays before its outside).
    if (editedBlends)
        std::stable_sort(list.blended.begin(), list.blended.end(),
                         [](const DrawItem& a, const DrawItem& b) { return a.blendDistance > b.blendDistance; });
    if (scene.light.enabled) {
        ObjectUniforms o;
        o.model = glm::scale(glm::translate(glm::mat4(1.0f), scene.light.position), glm::vec3(kGizmoRadius));
        const float peak = std::max({scene.light.color.r, scene.light.color.g, scene.light.color.b, 1e-4f});
        o.color = glm::vec4(scene.light.color / peak * kGizmoBrightness, 1.0f);
        list.gizmo = o;
        const MeshBounds& g = sources.gizmo;
        cover.add(o.model, g.boxMin, g.boxMax, g.sphereCentre, g.sphereRadius);
    }
    list.coverage = coverageBounds ? cover.rect() : PixelRect{0, 0, width, height};
}

} // namespace lookbench::render
