// The per-pixel tangent frame. With vertex tangents (glTF or the built-in primitives) it is
// re-orthogonalised against the interpolated normal (Gram-Schmidt); without them it is built from
// screen-space derivatives of position and UV (Mikkelsen 2010's cotangent frame, "Followup:
// Normal Mapping Without Precomputed Tangents"), which matches MikkTSpace on flat-ish triangles.
// Bitangent = cross(N, T) * w points toward the image's top (decreasing v), as in glTF.

mat3 tangentFrame(vec3 N, vec3 worldPosition, vec2 uv
#ifdef HAS_VERTEX_TANGENTS
                  , vec4 vertexTangent
#endif
)
{
#ifdef HAS_VERTEX_TANGENTS
    vec3 T = vertexTangent.xyz - N * dot(N, vertexTangent.xyz);
    float lenT = length(T);
    // A tangent parallel to the normal (broken data): fall back to any perpendicular vector.
    T = lenT > 1e-6 ? T / lenT : normalize(abs(N.y) < 0.99 ? cross(vec3(0, 1, 0), N) : cross(vec3(1, 0, 0), N));
    vec3 B = cross(N, T) * (vertexTangent.w < 0.0 ? -1.0 : 1.0);
    return mat3(T, B, N);
#else
    vec3 dp1 = dFdx(worldPosition), dp2 = dFdy(worldPosition);
    vec2 duv1 = dFdx(uv), duv2 = dFdy(uv);
    vec3 dp2perp = cross(dp2, N), dp1perp = cross(N, dp1);
    vec3 T = dp2perp * duv1.x + dp1perp * duv2.x;  // grows with u
    vec3 Bv = dp2perp * duv1.y + dp1perp * duv2.y; // grows with v
    // Gram-Schmidt and unit length: the frame is orthonormal like the vertex-tangent path.
    T = T - N * dot(N, T);
    float lenT = length(T);
    T = lenT > 1e-12 ? T / lenT : normalize(abs(N.y) < 0.99 ? cross(vec3(0, 1, 0), N) : cross(vec3(1, 0, 0), N));
    // Image top is -v, so the bitangent is minus the v direction; its sign gives the handedness.
    float w = dot(cross(N, T), -Bv) < 0.0 ? -1.0 : 1.0;
    return mat3(T, cross(N, T) * w, N);
#endif
}

// How far the UV mapping at this pixel is from stretching one direction to nothing: the shorter of
// dP/du and dP/dv over the longer, from screen-space derivatives (1 for a square mapping, 0.5 on a UV
// sphere's equator, 2 sin(theta) near its poles, where the texture's whole width meets in a point).
// C++ twin: renderer/math/bump.h uvIsotropy(). A degenerate UV footprint counts as isotropic.
float uvIsotropy(vec3 dpdx, vec3 dpdy, vec2 duvdx, vec2 duvdy)
{
    float det = duvdx.x * duvdy.y - duvdy.x * duvdx.y;
    if (abs(det) < 1e-30)
        return 1.0;
    vec3 dpdu = (dpdx * duvdy.y - dpdy * duvdx.y) / det;
    vec3 dpdv = (dpdy * duvdx.x - dpdx * duvdy.x) / det;
    float lu = length(dpdu), lv = length(dpdv);
    return min(lu, lv) / max(max(lu, lv), 1e-30);
}

// The share of the height map's effect (parallax and bump) kept at this isotropy: all of it down to
// 0.35 (a UV sphere 10 degrees from its pole), none below 0.1 (3 degrees). There every texel of a row
// is squeezed into a point, and its crevices and parallax shadows would converge into a black spot.
float heightEffectAtIsotropy(float isotropy)
{
    return smoothstep(0.1, 0.35, isotropy);
}
