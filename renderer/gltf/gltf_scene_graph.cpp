#include "gltf/gltf_scene_graph.h"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <cmath>

namespace lookbench {

namespace {

bool allFinite(const std::vector<double>& v)
{
    for (double d : v)
        if (!std::isfinite(d))
            return false;
    return true;
}

} // namespace

bool nodeLocalMatrix(const tinygltf::Node& node, glm::mat4* out, std::string* why)
{
    if (node.matrix.size() == 16) {
        if (!allFinite(node.matrix)) {
            *why = "its matrix has a NaN or infinite value";
            return false;
        }
        glm::mat4 m;
        for (int i = 0; i < 16; ++i)
            glm::value_ptr(m)[i] = float(node.matrix[size_t(i)]); // glTF is column-major, as GLM
        *out = m;
        return true;
    }
    if (!allFinite(node.translation) || !allFinite(node.rotation) || !allFinite(node.scale)) {
        *why = "its translation, rotation or scale has a NaN or infinite value";
        return false;
    }
    glm::mat4 m(1.0f);
    if (node.translation.size() == 3)
        m = glm::translate(m, glm::vec3(float(node.translation[0]), float(node.translation[1]),
                                        float(node.translation[2])));
    if (node.rotation.size() == 4) {
        // glTF stores (x, y, z, w); glm::quat's constructor takes w first.
        glm::quat q(float(node.rotation[3]), float(node.rotation[0]), float(node.rotation[1]), float(node.rotation[2]));
        const float len = glm::length(q);
        if (len > 0.0f)
            m *= glm::mat4_cast(q / len); // files often store slightly unnormalised quaternions
    }
    if (node.scale.size() == 3)
        m = glm::scale(m, glm::vec3(float(node.scale[0]), float(node.scale[1]), float(node.scale[2])));
    *out = m;
    return true;
}

void flattenScene(const tinygltf::Model& model, int sceneIndex, const SceneGraphLimits& limits,
                  std::vector<FlatNode>* out, std::vector<std::string>* warnings)
{
    const tinygltf::Scene& scene = model.scenes[size_t(sceneIndex)];
    const size_t nodeCount = model.nodes.size();
    // visited: reached once already (second parent or cycle); onPath: an ancestor of the current node.
    std::vector<char> visited(nodeCount, 0), onPath(nodeCount, 0);
    struct Frame {
        int node;
        int depth;
        glm::mat4 world;
        size_t nextChild;
    };
    std::vector<Frame> stack; // explicit, so no file can overflow the C++ stack
    bool depthReported = false, limitReported = false;

    auto enter = [&](int node, int parent, int depth, const glm::mat4& parentWorld) {
        const std::string from = parent < 0 ? "scene " + std::to_string(sceneIndex) : "node " + std::to_string(parent);
        if (node < 0 || size_t(node) >= nodeCount) {
            warnings->push_back(from + " names node " + std::to_string(node) + ", which does not exist; skipped");
            return;
        }
        if (onPath[size_t(node)]) {
            warnings->push_back("the node graph is recursive: node " + std::to_string(node) +
                                " is its own ancestor (through " + from + "); the cycle was cut");
            return;
        }
        if (visited[size_t(node)]) {
            warnings->push_back("node " + std::to_string(node) + " has more than one parent (" + from +
                                " again); it is drawn once");
            return;
        }
        if (depth > limits.maxDepth) {
            if (!depthReported)
                warnings->push_back("the node tree is deeper than " + std::to_string(limits.maxDepth) +
                                    " levels; nodes below were skipped");
            depthReported = true;
            return;
        }
        visited[size_t(node)] = 1;
        const tinygltf::Node& n = model.nodes[size_t(node)];
        glm::mat4 local;
        std::string why;
        if (!nodeLocalMatrix(n, &local, &why)) {
            warnings->push_back("node " + std::to_string(node) + " was skipped with its children: " + why);
            return;
        }
        const glm::mat4 world = parentWorld * local;
        if (n.mesh != -1) {
            if (n.mesh < 0 || size_t(n.mesh) >= model.meshes.size()) {
                warnings->push_back("node " + std::to_string(node) + " names mesh " + std::to_string(n.mesh) +
                                    ", which does not exist; skipped");
            } else if (out->size() >= limits.maxMeshNodes) {
                if (!limitReported)
                    warnings->push_back("more than " + std::to_string(limits.maxMeshNodes) +
                                        " mesh nodes; the rest were skipped");
                limitReported = true;
            } else {
                out->push_back({node, n.mesh, world});
            }
        }
        onPath[size_t(node)] = 1;
        stack.push_back({node, depth, world, 0});
    };

    for (int root : scene.nodes) {
        enter(root, -1, 0, glm::mat4(1.0f));
        while (!stack.empty()) {
            Frame& top = stack.back();
            const tinygltf::Node& n = model.nodes[size_t(top.node)];
            if (top.nextChild < n.children.size()) {
                const int child = n.children[top.nextChild++];
                // Copy what enter() needs: it may grow the stack and move `top`.
                const int parent = top.node, depth = top.depth + 1;
                const glm::mat4 world = top.world;
                enter(child, parent, depth, world);
            } else {
                onPath[size_t(top.node)] = 0;
                stack.pop_back();
            }
        }
    }
}

} // namespace lookbench
