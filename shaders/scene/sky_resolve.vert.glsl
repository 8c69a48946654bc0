// The multisample resolve's full-screen triangle (as display/fullscreen.vert.glsl) carrying the sky
// direction. The ray through NDC (x, y) has the direction (uSkyInverseViewProjection * (x, y, -1, 1)).xyz,
// affine in x and y, so interpolating it linearly across the triangle gives every pixel centre's
// direction exactly (to rounding) without a per-pixel matrix product and its uniform reads
// (measured: docs/performance.md). The corners are rotated into the environment's frame here
// for the same reason (a rotation is linear too).
#include "scene/frame_uniforms.glsl"

noperspective out vec3 vSkyDirection;

void main()
{
    vec2 ndc = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2)) * 2.0 - 1.0;
    gl_Position = vec4(ndc, 0.0, 1.0);
    // The point on the near plane in the sky's frame (rotation-only view, eye at the origin), w > 0.
    vSkyDirection = environmentDirection((uSkyInverseViewProjection * vec4(ndc, -1.0, 1.0)).xyz);
}
