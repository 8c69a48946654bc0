// Lat-long (equirectangular) mapping of CONVENTIONS.md. C++ twin: renderer/math/lat_long.h, same names.
// u = 0.5 + phi / 2pi with phi = atan(z, x); v = 0.5 - elevation / pi with elevation = asin(y);
// v counts from the TOP row of the image file, which is uploaded as texture row 0.
#include "constants.glsl"

vec2 latLongFromDirection(vec3 d)
{
    float phi = atan(d.z, d.x);
    float elevation = asin(clamp(d.y, -1.0, 1.0));
    return vec2(0.5 + phi / TWO_PI, 0.5 - elevation / PI);
}

vec3 directionFromLatLong(vec2 uv)
{
    float phi = TWO_PI * (uv.x - 0.5);
    float elevation = PI * (0.5 - uv.y);
    return vec3(cos(elevation) * cos(phi), sin(elevation), cos(elevation) * sin(phi));
}
