#pragma once
// Measures how far a GPU bake landed from the CPU references (renderer/math/ibl_reference.h): reads
// back the cube texels nearest to `directions` spread directions and compares them with references
// integrated from the lat-long source itself. Fills maxAbsError, rmsError and maxRelError of the
// matching PassReports ("environment", "irradiance", "prefilter_<m>").

#include "ibl/ibl_baker.h"

#include <vector>

namespace lookbench {

struct CubeTexel {
    int face, x, y;
};

// Reads all six faces of mip `level` of a cube texture (RGBA32F) as RGB.
std::vector<glm::vec3> readCubeLevel(GLuint cube, int level, int size);
// The texel of a size x size cube whose centre is closest to direction d.
CubeTexel cubeTexelForDirection(const glm::dvec3& d, int size);

void measureBakeErrors(const HdrImage& source, const EnvironmentMaps& maps, const BakeSettings& settings,
                       std::vector<PassReport>& reports, int directions = 48);

// The build-time BRDF LUT against an independent 2^18-sample half-vector reference at `texels`
// texels including the corners and the grazing column; returns its report ("brdf_lut").
PassReport measureBrdfLutError(int texels = 48, unsigned referenceSamples = 1u << 18);

} // namespace lookbench
