#pragma once
// What casts the point light's shadow (issue 22): the frame's opaque draws but the ground plane, in
// view or not (DrawList::shadowCasters), and the sphere that bounds them (for
// render/shadow_frustum.h). Plain C++ on the DrawList.

#include "render/draw_list.h"

#include <glm/glm.hpp>

namespace lookbench::render {

struct CasterBounds {
    bool any = false;
    glm::vec3 centre{0.0f};
    float radius = 0.0f;
};

// Contact occlusion (USE_CONTACT_OCCLUSION, shaders/pbr/contact_occlusion.glsl): the preview sphere as
// (world centre, radius) for its UBO at binding 6. A non-uniform scale is taken at its largest axis.
constexpr unsigned kContactOcclusionBinding = 6;
glm::vec4 contactOccluderSphere(const Transform& sphereTransform);

// The bounding sphere of the casters' world bounding spheres.
CasterBounds shadowCasterBounds(const DrawList& list, const DrawSources& sources);

} // namespace lookbench::render
