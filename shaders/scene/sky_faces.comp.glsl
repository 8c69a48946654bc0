// The environment cube's mip 0 as six 2D layers with a one-texel border taken from the adjacent
// faces (the texels GL's seamless cube filtering reads across an edge; a corner's border texel is
// the mean of the three faces' corner texels). Bilinear filtering of a layer at the face's texel
// coordinate plus one is then the seamless cube lookup, without its face selection and edge code,
// which make llvmpipe's cube fetch the dearer: the 1-sample skybox draws its faces from these.
#include "common/cube_map.glsl"

layout(local_size_x = 8, local_size_y = 8, local_size_z = 1) in;
#ifndef CUBE_FORMAT
#error "scene/sky_faces.comp.glsl: define CUBE_FORMAT, the environment cube's image format"
#endif
layout(CUBE_FORMAT, binding = 0) uniform readonly imageCube uCube;
layout(rgba32f, binding = 1) uniform writeonly image2DArray uFaces;
layout(location = 0) uniform int uSize; // the cube's face edge; the layers are uSize + 2 wide

// The cube face holding direction `d` (GL's table 8.19) and d's two face coordinates, not divided
// by the major axis: for a direction just beyond a face's edge they are the neighbour's edge
// coordinate (+-1) and the shared position along the edge, so they name the neighbour's texel
// exactly.
int faceOf(vec3 d, out vec2 raw)
{
    vec3 a = abs(d);
    if (a.x >= a.y && a.x >= a.z) {
        raw = d.x > 0.0 ? vec2(-d.z, -d.y) : vec2(d.z, -d.y);
        return d.x > 0.0 ? 0 : 1;
    }
    if (a.y >= a.z) {
        raw = d.y > 0.0 ? vec2(d.x, d.z) : vec2(d.x, -d.z);
        return d.y > 0.0 ? 2 : 3;
    }
    raw = d.z > 0.0 ? vec2(d.x, -d.y) : vec2(-d.x, -d.y);
    return d.z > 0.0 ? 4 : 5;
}

// Texel `t` of face `face`, where t may be one step beyond one edge.
vec4 texelAcrossEdges(int face, ivec2 t)
{
    if (all(greaterThanEqual(t, ivec2(0))) && all(lessThan(t, ivec2(uSize))))
        return imageLoad(uCube, ivec3(t, face));
    vec2 raw;
    int neighbour = faceOf(cubeFaceDirection(face, (vec2(t) + 0.5) / float(uSize)), raw);
    ivec2 n = clamp(ivec2(floor((raw + 1.0) * 0.5 * float(uSize))), ivec2(0), ivec2(uSize - 1));
    return imageLoad(uCube, ivec3(n, neighbour));
}

void main()
{
    ivec3 id = ivec3(gl_GlobalInvocationID);
    if (id.x >= uSize + 2 || id.y >= uSize + 2)
        return;
    ivec2 t = id.xy - 1;
    ivec2 inside = clamp(t, ivec2(0), ivec2(uSize - 1));
    vec4 v;
    if (t.x != inside.x && t.y != inside.y) // a corner: three faces meet there
        v = (imageLoad(uCube, ivec3(inside, id.z)) + texelAcrossEdges(id.z, ivec2(t.x, inside.y)) +
             texelAcrossEdges(id.z, ivec2(inside.x, t.y))) / 3.0;
    else
        v = texelAcrossEdges(id.z, t);
    imageStore(uFaces, id, v);
}
