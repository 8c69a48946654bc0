#pragma once
// The scenes `lookbench bench` times, built in memory so the benchmark needs no files but the HDRIs:
//   sphere   the editor's default: one 64 x 64-segment sphere, one point light, IBL, skybox
//   plane    the ground plane with a generated height map (parallax occlusion), one light, IBL
//   grid     the classic tutorial IBL scene, built as it is: 7 x 7 spheres of 64 x 64 segments,
//            2.5 apart at z = -2, metallic = row / 7, roughness = clamp(column / 7, 0.05, 1),
//            albedo (0.5, 0, 0), 4 point lights of 300 at (+-10, +-10, 10), camera at (0, 0, 3)
//            looking down -Z with a 45 degree vertical field of view; IBL and skybox
//   model    a 1,002,528-triangle height field (709 x 709 vertices, the surface bench_gltf_load
//            loads from a .glb), with the scene's material, framed by its bounds

#include "gltf/model_data.h"
#include "image/hdr_image.h"
#include "scene/scene_description.h"

#include <memory>
#include <string>
#include <vector>

namespace lookbench::bench {

enum class BenchScene { Sphere, PlaneParallax, SphereGrid, MillionTriangles };

const char* benchSceneName(BenchScene s); // "sphere", "plane_parallax", "grid_7x7", "model_1m"
std::vector<BenchScene> allBenchScenes();

struct BenchSceneSetup {
    SceneDescription scene;
    std::shared_ptr<const ModelData> model; // set for the grid and the 1M-triangle model
};

// `heightMapPath`: a height PNG for the plane (writeBenchHeightMap). `aspect` frames the model.
BenchSceneSetup makeBenchScene(BenchScene which, const std::string& heightMapPath, float aspect);

// The tutorial's grid as a model: one primitive and one material per sphere (49 draws).
ModelData makeSphereGridModel();
// A wavy height field of `gridVertices`^2 vertices over [0, 1]^2 in XZ (2 (n - 1)^2 triangles).
ModelData makeHeightFieldModel(int gridVertices);

// Writes a size x size 8-bit height map (round bumps, 1 = highest) to `path`; "" or the error.
std::string writeBenchHeightMap(const std::string& path, int size);
// A 1024 x 512 sky (0.2 .. 1.0 radiance, brighter toward the zenith) with a sun disc of
// `sunRadiance` at 30 degrees elevation: the stiff case of filtered importance sampling.
HdrImage makeSunSky(float sunRadiance);

} // namespace lookbench::bench
