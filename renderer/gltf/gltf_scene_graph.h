#pragma once
// Flattens a glTF scene's node tree into (node, mesh, world matrix) entries, with guards against
// files whose node "tree" is not one: cycles, nodes with several parents, absurd depth, bad indices,
// non-finite matrices. Such parts are cut and reported; the rest of the scene still loads.

#include "gltf/tinygltf_include.h"

#include <glm/glm.hpp>

#include <string>
#include <vector>

namespace lookbench {

struct FlatNode {
    int node = -1;
    int mesh = -1;
    glm::mat4 world{1.0f};
};

struct SceneGraphLimits {
    int maxDepth = 256;            // nesting deeper than this is cut
    size_t maxMeshNodes = 1 << 20; // mesh-carrying nodes kept at most
};

// The local matrix of `node`: `matrix` when it has 16 values, else T * R * S. A zero quaternion
// becomes the identity rotation. Returns false (and sets *why) for non-finite values.
bool nodeLocalMatrix(const tinygltf::Node& node, glm::mat4* out, std::string* why);

// Walks scene `sceneIndex` depth first. Appends mesh nodes to *out and one line per problem to *warnings.
void flattenScene(const tinygltf::Model& model, int sceneIndex, const SceneGraphLimits& limits,
                  std::vector<FlatNode>* out, std::vector<std::string>* warnings);

} // namespace lookbench
