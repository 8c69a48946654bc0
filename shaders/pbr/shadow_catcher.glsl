// Shadow catcher (issue 22, USE_SHADOW_CATCHER): the ground plane's shading with and without the
// objects' shadows and occlusion; the plane writes premultiplied black at the opacity of what the
// shadows take, blended over the background (ONE, ONE_MINUS_SRC_ALPHA): the frame shows the
// background times shadowed / unshadowed, a transparent export alpha = opacity with black colour.
// C++ twin: math::shadowCatcherOpacity() in renderer/math/shadow_catcher.h.
float shadowCatcherOpacity(vec3 shadowed, vec3 unshadowed)
{
    const vec3 rec709 = vec3(0.2126, 0.7152, 0.0722);
    float lit = dot(unshadowed, rec709);
    if (!(lit > 1e-8))
        return 0.0; // no light, no shadow
    return clamp(1.0 - dot(shadowed, rec709) / lit, 0.0, 1.0);
}
