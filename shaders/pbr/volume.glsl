// KHR_materials_volume under MATERIAL_VOLUME (docs/lobe-volume.md). C++ twins of the same names:
// renderer/math/volume_transmission.h. The refracted view ray crosses the thickness, the
// environment is looked up toward its exit point from the eye (the Khronos Sample Viewer's way,
// with the prefiltered environment in place of its framebuffer), and Beer-Lambert absorption along
// the path tints it. uVolume.rgb is the absorption coefficient per mesh unit, precomputed per material.

struct VolumeLookup {
    vec3 direction;     // world direction of the transmitted environment
    vec3 transmittance; // exp(-sigma path)
};

vec3 volumeTransmittance(vec3 absorption, float pathLength)
{
    return exp(-absorption * max(pathLength, 0.0));
}

float transmissionRoughness(float perceptualRoughness, float ior)
{
    return perceptualRoughness * clamp(ior * 2.0 - 2.0, 0.0, 1.0);
}

VolumeLookup volumeTransmissionLookup(vec3 position, vec3 N, vec3 V, vec3 eye, float ior, float thickness,
                                      vec3 absorption)
{
    // The thickness is in mesh units: scaled per axis by the model matrix, as glTF defines it.
    vec3 modelScale = vec3(length(uModel[0].xyz), length(uModel[1].xyz), length(uModel[2].xyz));
    vec3 refracted = refract(-V, N, 1.0 / max(ior, 1.0));
    float len = length(refracted);
    vec3 ray = len > 0.0 ? refracted / len * max(thickness, 0.0) * modelScale : vec3(0.0);
    vec3 toExit = position + ray - eye;
    float exitDistance = length(toExit);
    VolumeLookup o;
    o.direction = exitDistance > 0.0 ? toExit / exitDistance : -V;
    o.transmittance = volumeTransmittance(absorption, length(ray));
    return o;
}
