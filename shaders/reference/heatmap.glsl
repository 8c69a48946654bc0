// Signed heat map of the difference view; renderer/math/reference_heatmap.h is the C++ twin (the
// editor's scale bar is drawn with it). s in [-1, 1]: 0 is black, positive (real-time brighter than
// the reference) runs red -> yellow -> white, negative (real-time darker) blue -> cyan -> white.
// Returns display code values (drawn as they are, no tonemapping).
vec3 differenceHeatColour(float s)
{
    float u = clamp(abs(s), 0.0, 1.0) * 3.0;
    vec3 ramp = clamp(vec3(u, u - 1.0, u - 2.0), 0.0, 1.0);
    return s >= 0.0 ? ramp : ramp.zyx;
}

// Relative luminance error of the real-time value against the reference mean; the floor keeps
// near-black pixels (where any absolute error is invisible) from dominating.
float relativeLuminanceError(vec3 realtime, vec3 reference)
{
    const vec3 rec709 = vec3(0.2126, 0.7152, 0.0722);
    float yRef = dot(reference, rec709);
    return (dot(realtime, rec709) - yRef) / max(yRef, 1e-3);
}
