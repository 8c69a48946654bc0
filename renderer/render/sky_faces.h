#pragma once
// The environment cube's mip 0 as six bordered 2D layers (shaders/scene/sky_faces.comp.glsl), from
// which the skybox of 1-sample frames draws the environment's sky: on llvmpipe a 2D array fetch is
// cheaper than the seamless cube lookup (measured: docs/performance.md), for the same
// filtered values. A copy as large as the cube's mip 0, made on first use after the environment
// changed; environments above kMaxSkyFaceSize keep the cube lookup rather than hold it.

#include "gl/gl_objects.h"
#include "gl/shader_library.h"
#include "ibl/environment_maps.h"

#include <cstddef>

namespace lookbench::render {

class SkyFaces {
public:
    // 101 MB of faces at 1024; 2048 would need 403 MB.
    static constexpr int kMaxSkyFaceSize = 1024;
    // GPU bytes of the faces made for an environment of this face edge (0 where none are made).
    static std::size_t bytesFor(int environmentSize);

    // The next ensure() makes the faces anew (a new environment was set).
    void invalidate() { m_stale = true; }
    // The faces of `environment`, made now if they are stale; 0 if it has none: no valid cube, a face
    // edge over kMaxSkyFaceSize, or a cube format other than RGBA32F / RGBA16F.
    GLuint ensure(const EnvironmentMaps* environment, ShaderLibrary& shaders);

private:
    gl::Texture m_faces;
    bool m_stale = true;
};

} // namespace lookbench::render
