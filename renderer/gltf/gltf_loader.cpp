#include "gltf/gltf_loader.h"

#include "core/input_file.h"

#include "gltf/gltf_accessors.h"
#include "gltf/gltf_images.h"
#include "gltf/gltf_json_check.h"
#include "gltf/gltf_materials.h"
#include "gltf/gltf_primitives.h"
#include "gltf/gltf_scene_graph.h"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <map>
#include <new>
#include <sstream>
#include <unordered_map>
#include <unordered_set>

namespace lookbench {

namespace {

// Thrown inside the loader to stop with a message; caught in loadGltf and prefixed with the path.
struct LoadFailure {
    std::string what;
};

// tinygltf's messages are newline-separated; we want one line.
std::string oneLine(const std::string& text)
{
    std::string out;
    std::istringstream lines(text);
    for (std::string line; std::getline(lines, line);) {
        while (!line.empty() && (line.back() == '\r' || line.back() == ' '))
            line.pop_back();
        if (line.empty())
            continue;
        if (!out.empty())
            out += "; ";
        out += line;
    }
    return out;
}

std::vector<std::string> lines(const std::string& text)
{
    std::vector<std::string> out;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);)
        if (!oneLine(line).empty())
            out.push_back(oneLine(line));
    return out;
}

std::string joinNames(const std::vector<std::string>& names)
{
    std::string out;
    for (const std::string& n : names)
        out += (out.empty() ? "" : ", ") + n;
    return out;
}

std::vector<unsigned char> readWholeFile(const std::string& path, size_t maxBytes)
{
    if (std::string why = checkInputFile(path, InputKind::Model); !why.empty())
        throw LoadFailure{why};
    std::error_code ec;
    const std::uintmax_t size = std::filesystem::file_size(path, ec);
    if (ec)
        throw LoadFailure{"cannot read the file (" + ec.message() + ")"};
    if (size == 0)
        throw LoadFailure{"the file is empty"};
    if (size > maxBytes)
        throw LoadFailure{"the file is " + std::to_string(size) + " bytes, more than the limit of " +
                          std::to_string(maxBytes)};
    std::vector<unsigned char> bytes;
    if (std::string why = readInputFile(path, InputKind::Model, bytes); !why.empty())
        throw LoadFailure{why};
    return bytes;
}

std::string cameraLine(const tinygltf::Camera& c, size_t index)
{
    std::ostringstream s;
    s.precision(4);
    s << (c.name.empty() ? "camera " + std::to_string(index) : c.name);
    if (c.type == "perspective")
        s << " (perspective, yfov " << c.perspective.yfov * 180.0 / 3.14159265358979323846 << " deg)";
    else if (c.type == "orthographic")
        s << " (orthographic, xmag " << c.orthographic.xmag << ", ymag " << c.orthographic.ymag << ")";
    else
        s << " (unknown type '" << c.type << "')";
    return s.str();
}

// A warning's shape: numbers and quoted names replaced, so "accessor 12 of 'Leaf'" and "accessor 13
// of 'Twig'" count as alike.
std::string warningShape(const std::string& line)
{
    std::string shape;
    bool inQuote = false;
    for (size_t i = 0; i < line.size(); ++i) {
        const char c = line[i];
        if (c == '\'') {
            inQuote = !inQuote;
            shape += "'*'";
        } else if (inQuote) {
            continue;
        } else if (c >= '0' && c <= '9') {
            if (shape.empty() || shape.back() != '#')
                shape += '#';
        } else {
            shape += c;
        }
    }
    return shape;
}

} // namespace

void collapseRepeatedWarnings(std::vector<std::string>& warnings, size_t keepPerShape)
{
    std::unordered_map<std::string, size_t> seen;     // shape -> how many lines so far, repeats included
    std::unordered_map<std::string, size_t> keptOf;   // shape -> how many of them are kept
    std::unordered_map<std::string, size_t> lastKept; // shape -> index in `kept` of its last kept line
    std::unordered_set<std::string> exact;
    std::vector<std::string> kept;
    for (std::string& line : warnings) {
        if (!exact.insert(line).second) {
            ++seen[warningShape(line)];
            continue;
        }
        const std::string shape = warningShape(line);
        ++seen[shape];
        if (keptOf[shape] < keepPerShape) {
            ++keptOf[shape];
            lastKept[shape] = kept.size();
            kept.push_back(std::move(line));
        }
    }
    std::vector<std::string> out;
    std::vector<std::string> summaryAfter(kept.size());
    for (const auto& [shape, count] : seen)
        if (count > keptOf[shape])
            summaryAfter[lastKept[shape]] = "... and " + std::to_string(count - keptOf[shape]) + " more like it";
    for (size_t i = 0; i < kept.size(); ++i) {
        out.push_back(std::move(kept[i]));
        if (!summaryAfter[i].empty())
            out.push_back(std::move(summaryAfter[i]));
    }
    warnings = std::move(out);
}

namespace {

class Loader {
public:
    Loader(const std::string& path, const GltfLoadOptions& options) : m_path(path), m_options(options) {}

    ModelData run()
    {
        m_out.path = m_path;
        const std::vector<unsigned char> file = readWholeFile(m_path, m_options.maxFileBytes);
        if (file.size() > std::numeric_limits<unsigned int>::max())
            throw LoadFailure{"the file is larger than 4 GiB"}; // tinygltf takes 32-bit sizes
        step(0.05f);
        parse(file);
        step(0.3f);
        checkExtensions();
        const int scene = chooseScene();
        std::vector<FlatNode> nodes;
        SceneGraphLimits limits;
        limits.maxDepth = m_options.maxNodeDepth;
        limits.maxMeshNodes = m_options.maxInstances;
        flattenScene(m_model, scene, limits, &nodes, &m_out.warnings);
        buildPrimitives(nodes);
        buildInstances(nodes);
        for (size_t i = 0; i < m_model.cameras.size(); ++i)
            m_out.cameras.push_back(cameraLine(m_model.cameras[i], i));
        collapseRepeatedWarnings(m_out.warnings);
        step(1.0f);
        return std::move(m_out);
    }

private:
    void step(float fraction)
    {
        if (m_options.cancel && m_options.cancel->load())
            throw LoadFailure{"loading was cancelled"};
        if (m_options.progress)
            m_options.progress(fraction);
    }

    void parse(const std::vector<unsigned char>& file)
    {
        tinygltf::TinyGLTF parser;
        installGuardedFileReads(parser, &m_images.fileFailures);
        m_images.model = &m_model;
        installImageByteKeeper(parser, m_images);
        std::string err, warn;
        const std::string baseDir = std::filesystem::path(m_path).parent_path().string();
        const bool binary = file.size() >= 4 && std::memcmp(file.data(), "glTF", 4) == 0;
        const JsonChunk chunk = binary ? glbJsonChunk(file.data(), file.size())
                                       : JsonChunk{reinterpret_cast<const char*>(file.data()), file.size()};
        if (chunk.data)
            if (std::string shape = checkGltfJsonShape(chunk.data, chunk.size, &m_out.warnings); !shape.empty())
                throw LoadFailure{"not a valid glTF file: " + shape};
        const bool ok = binary ? parser.LoadBinaryFromMemory(&m_model, &err, &warn, file.data(),
                                                             static_cast<unsigned int>(file.size()), baseDir)
                               : parser.LoadASCIIFromString(&m_model, &err, &warn,
                                                            reinterpret_cast<const char*>(file.data()),
                                                            static_cast<unsigned int>(file.size()), baseDir);
        if (!ok) {
            const std::string why = oneLine(err.empty() ? warn : err);
            throw LoadFailure{"not a valid glTF file: " + (why.empty() ? std::string("the parser gave no reason") : why)};
        }
        for (const std::string& line : lines(warn)) {
            // An image file that could not be read is reported once, per image, with its reason
            // (GltfMaterialMapper); tinygltf's own lines about it would say it twice more.
            const bool aboutImageFile = line.rfind("File not found", 0) == 0 || line.rfind("File read error", 0) == 0 ||
                                        line.rfind("Failed to load external 'uri' for image", 0) == 0;
            if (!aboutImageFile)
                m_out.warnings.push_back("glTF parser: " + line);
        }
    }

    void checkExtensions()
    {
        std::vector<std::string> required, used;
        for (const std::string& e : m_model.extensionsRequired)
            if (!isSupportedGltfExtension(e))
                required.push_back(e);
        if (!required.empty())
            throw LoadFailure{"it requires the unsupported extension" + std::string(required.size() > 1 ? "s " : " ") +
                              joinNames(required) + " (extensionsRequired)"};
        for (const std::string& e : m_model.extensionsUsed)
            if (!isSupportedGltfExtension(e))
                used.push_back(e);
        if (!used.empty())
            m_out.warnings.push_back("unsupported extensions, ignored: " + joinNames(used));
    }

    int chooseScene()
    {
        if (m_model.scenes.empty())
            throw LoadFailure{"it has no scene (the 'scenes' array is missing or empty)"};
        int scene = m_model.defaultScene;
        if (scene < 0 || size_t(scene) >= m_model.scenes.size()) {
            if (scene != -1)
                m_out.warnings.push_back("the default scene " + std::to_string(scene) +
                                         " does not exist; scene 0 is shown");
            scene = 0;
        }
        m_out.sceneName = m_model.scenes[size_t(scene)].name.empty() ? "scene " + std::to_string(scene)
                                                                      : m_model.scenes[size_t(scene)].name;
        return scene;
    }

    std::string primitiveName(int mesh, size_t primitive) const
    {
        const std::string& name = m_model.meshes[size_t(mesh)].name;
        return "mesh " + std::to_string(mesh) + (name.empty() ? "" : " ('" + name + "')") + " primitive " +
               std::to_string(primitive);
    }

    void buildPrimitives(const std::vector<FlatNode>& nodes)
    {
        // Only the meshes the scene uses, each once, in first-use order.
        std::vector<int> meshes;
        for (const FlatNode& n : nodes)
            if (!m_primitiveOf.count(n.mesh)) {
                m_primitiveOf[n.mesh] = {};
                meshes.push_back(n.mesh);
            }
        double totalVertices = 0.0, doneVertices = 0.0;
        for (int m : meshes)
            for (const tinygltf::Primitive& p : m_model.meshes[size_t(m)].primitives)
                if (const auto it = p.attributes.find("POSITION"); it != p.attributes.end())
                    totalVertices += double(accessorCount(m_model, it->second));
        GltfMaterialMapper materials(m_model, m_images, m_options.maxTextureSize, &m_out);
        size_t vertexBudget = m_options.maxTotalVertices;
        bool reportedMorph = false;
        for (int m : meshes) {
            const auto& prims = m_model.meshes[size_t(m)].primitives;
            std::vector<int>& ours = m_primitiveOf[m];
            for (size_t p = 0; p < prims.size(); ++p) {
                const tinygltf::Primitive& src = prims[p];
                const std::string name = primitiveName(m, p);
                PrimitiveBuildOptions po;
                po.maxVertices = std::min(m_options.maxVerticesPerPrimitive, vertexBudget);
                po.maxIndices = m_options.maxIndicesPerPrimitive;
                po.needsTangents = m_options.generateTangentsForNormalMaps &&
                                   materials.hasNormalMap(src.material, &po.tangentUvSet);
                ModelPrimitive prim;
                prim.name = name;
                std::vector<std::string> notes;
                const std::string err = buildPrimitive(m_model, src, po, &prim.mesh, &notes);
                for (const std::string& note : notes)
                    m_out.warnings.push_back(name + ": " + note);
                if (!src.targets.empty() && !reportedMorph) {
                    m_out.warnings.push_back(name + ": morph targets are not supported; the base shape is drawn");
                    reportedMorph = true;
                }
                if (!err.empty()) {
                    m_out.warnings.push_back(name + " was skipped: " + err);
                    ours.push_back(-1);
                } else {
                    vertexBudget -= std::min(vertexBudget, prim.mesh.vertices.size());
                    prim.material = materials.material(src.material);
                    ours.push_back(int(m_out.primitives.size()));
                    m_out.primitives.push_back(std::move(prim));
                }
                if (const auto it = src.attributes.find("POSITION"); it != src.attributes.end())
                    doneVertices += double(accessorCount(m_model, it->second));
                step(0.3f + 0.69f * float(totalVertices > 0.0 ? doneVertices / totalVertices : 1.0));
            }
        }
    }

    void buildInstances(const std::vector<FlatNode>& nodes)
    {
        bool any = false;
        glm::vec3 lo(0.0f), hi(0.0f);
        bool full = false;
        for (size_t i = 0; i < nodes.size() && !full; ++i) {
            const FlatNode& n = nodes[i];
            for (int p : m_primitiveOf[n.mesh]) {
                if (p < 0)
                    continue;
                if (m_out.instances.size() >= m_options.maxInstances) {
                    m_out.warnings.push_back("more than " + std::to_string(m_options.maxInstances) +
                                             " instances; the rest were skipped");
                    full = true;
                    break;
                }
                ModelInstance inst;
                inst.primitive = p;
                inst.world = n.world;
                inst.mirrored = glm::determinant(glm::mat3(n.world)) < 0.0f;
                m_out.instances.push_back(inst);
            }
        }
        if (m_out.instances.empty()) {
            std::string why = "the scene has nothing to draw";
            if (!m_out.warnings.empty())
                why = "nothing could be loaded: " + joinWarnings();
            throw LoadFailure{why};
        }
        for (const ModelInstance& inst : m_out.instances) {
            const MeshData& mesh = m_out.primitives[size_t(inst.primitive)].mesh;
            glm::vec3 a, b;
            transformBounds(inst.world, mesh.boundsMin, mesh.boundsMax, &a, &b);
            lo = any ? glm::min(lo, a) : a;
            hi = any ? glm::max(hi, b) : b;
            any = true;
        }
        m_out.boundsMin = lo;
        m_out.boundsMax = hi;
    }

    std::string joinWarnings() const
    {
        std::string out;
        for (const std::string& w : m_out.warnings)
            out += (out.empty() ? "" : "; ") + w;
        return out;
    }

    const std::string& m_path;
    const GltfLoadOptions& m_options;
    tinygltf::Model m_model;
    EncodedImages m_images;
    ModelData m_out;
    std::map<int, std::vector<int>> m_primitiveOf; // glTF mesh -> our primitive per glTF primitive (-1: skipped)
};

} // namespace

std::optional<ModelData> loadGltf(const std::string& path, const GltfLoadOptions& options, std::string* error)
{
    std::string why;
    try {
        return Loader(path, options).run();
    } catch (const LoadFailure& f) {
        why = f.what;
    } catch (const std::bad_alloc&) {
        why = "not enough memory to load it";
    } catch (const std::exception& e) {
        why = std::string("unexpected error: ") + e.what();
    }
    if (error)
        *error = path + ": " + why;
    return std::nullopt;
}

} // namespace lookbench
