// GL cube face orientation (GL 4.5 spec table 8.19). C++ twin: renderer/math/cube_map.{h,cpp}, same names.
// Used by compute passes that write cube faces as image layers.
vec3 cubeFaceDirection(int face, vec2 st)
{
    vec2 c = 2.0 * st - 1.0;
    if (face == 0) return vec3(1.0, -c.y, -c.x);
    if (face == 1) return vec3(-1.0, -c.y, c.x);
    if (face == 2) return vec3(c.x, 1.0, c.y);
    if (face == 3) return vec3(c.x, -1.0, -c.y);
    if (face == 4) return vec3(c.x, -c.y, 1.0);
    return vec3(-c.x, -c.y, -1.0);
}

float areaElement(float x, float y)
{
    return atan(x * y, sqrt(x * x + y * y + 1.0));
}

// Exact solid angle of texel (x, y) of a size x size face.
float cubeTexelSolidAngle(ivec2 texel, int size)
{
    float inv = 1.0 / float(size);
    vec2 p0 = 2.0 * vec2(texel) * inv - 1.0;
    vec2 p1 = 2.0 * vec2(texel + 1) * inv - 1.0;
    return areaElement(p0.x, p0.y) - areaElement(p0.x, p1.y) - areaElement(p1.x, p0.y)
         + areaElement(p1.x, p1.y);
}
