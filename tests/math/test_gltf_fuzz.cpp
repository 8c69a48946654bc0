// Fuzz-style robustness: a valid textured, normal-mapped model is mutated a bounded number of times
// (fixed seed, so a failure reproduces) at the byte level and at the JSON level; every load must
// return either a model or an error naming the file, and never crash or hang. Run it under the
// sanitizer build (-DLOOKBENCH_SANITIZE=ON) as well: out-of-bounds reads then fail loudly.
#include "gltf/gltf_loader.h"
#include "support/test_support.h"
#include "test_gltf_fixtures.h"

#include <QTest>

#include <random>

using namespace lookbench;
using namespace gltftest;

namespace {

Builder richModel(const test::TempDir& dir)
{
    writePng(dir.file("tex.png"), 4, 4, std::vector<std::uint8_t>(64, 180));
    const std::vector<std::uint8_t> png = readFile(dir.file("tex.png"));
    Builder b = quadModel();
    const int view = b.addView(png.data(), png.size());
    b.add("images", {{"bufferView", view}, {"mimeType", "image/png"}});
    b.add("samplers", {{"magFilter", 9728}, {"minFilter", 9986}, {"wrapS", 33071}});
    b.add("textures", {{"source", 0}, {"sampler", 0}});
    b.add("materials", {{"pbrMetallicRoughness",
                         {{"baseColorTexture", {{"index", 0}, {"extensions", {{"KHR_texture_transform",
                                                                               {{"scale", {2, 2}}, {"rotation", 0.5}}}}}}},
                          {"metallicRoughnessTexture", {{"index", 0}}}}},
                        {"normalTexture", {{"index", 0}, {"scale", 0.5}}},
                        {"occlusionTexture", {{"index", 0}}},
                        {"alphaMode", "BLEND"}});
    b.doc["meshes"][0]["primitives"][0]["material"] = 0;
    b.addMesh({b.primitive({0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0}, {}, {0, 0, 1, 0, 0, 1, 1, 1}, {}, 5)}, "Strip");
    b.addNode({{"mesh", 1}, {"translation", {0, 0, 1}}, {"children", {0}}});
    b.doc["scenes"][0]["nodes"] = {1};
    b.add("cameras", {{"type", "perspective"}, {"perspective", {{"yfov", 0.7}, {"znear", 0.1}}}});
    b.doc["extensionsUsed"] = {"KHR_texture_transform"};
    return b;
}

// Values that break naive arithmetic: negatives, zero, off-by-one, 32-bit edges, huge, fractions.
const std::vector<json> kInteresting = {-1, 0, 1, 2, 3, 4, 7, 255, 65535, 2147483647, -2147483648LL,
                                        4294967295LL, 1000000000000LL, 1e300, -1e300, 0.5, 5126, 5125, 9729,
                                        "x", json::array(), json::object(), nullptr, true};

void collectPointers(const json& j, const json::json_pointer& at, std::vector<json::json_pointer>* out)
{
    out->push_back(at);
    if (j.is_object())
        for (auto it = j.begin(); it != j.end(); ++it)
            collectPointers(it.value(), at / it.key(), out);
    else if (j.is_array())
        for (size_t i = 0; i < j.size(); ++i)
            collectPointers(j[i], at / i, out);
}

struct Outcome {
    int loaded = 0;
    int failed = 0;
};

void loadAndCheck(const std::string& path, Outcome* outcome)
{
    std::string error;
    const auto model = loadGltf(path, {}, &error);
    if (model) {
        ++outcome->loaded;
        // A model that loads must be self-consistent: every instance and index is in range.
        for (const ModelInstance& inst : model->instances)
            QVERIFY(inst.primitive >= 0 && size_t(inst.primitive) < model->primitives.size());
        for (const ModelPrimitive& p : model->primitives) {
            for (std::uint32_t i : p.mesh.indices)
                QVERIFY(i < p.mesh.vertices.size());
            for (const Vertex& v : p.mesh.vertices)
                QVERIFY(std::isfinite(v.position.x + v.position.y + v.position.z + v.normal.x + v.normal.y +
                                      v.normal.z + v.tangent.x + v.tangent.y + v.tangent.z));
            QVERIFY(p.material < int(model->materials.size()));
        }
    } else {
        ++outcome->failed;
        QVERIFY2(error.rfind(path + ": ", 0) == 0 && error.size() > path.size() + 2, error.c_str());
    }
}

} // namespace

class GltfFuzzTest : public QObject {
    Q_OBJECT
private slots:
    void byteMutationsOfGlb()
    {
        test::TempDir dir;
        const std::vector<std::uint8_t> valid = readFile(richModel(dir).write(dir.path(), "rich", Container::Glb));
        std::mt19937 rng(20261213);
        Outcome outcome;
        const std::string path = dir.file("mutant.glb");
        for (int iteration = 0; iteration < 800; ++iteration) {
            std::vector<std::uint8_t> bytes = valid;
            const int edits = 1 + int(rng() % 8);
            for (int e = 0; e < edits; ++e) {
                const size_t at = rng() % bytes.size();
                switch (rng() % 4) {
                case 0: bytes[at] ^= std::uint8_t(1u << (rng() % 8)); break;
                case 1: bytes[at] = std::uint8_t(rng()); break;
                case 2: bytes.resize(at + 1); break; // truncation
                default: bytes[at] = std::uint8_t(rng() % 2 ? 0xFF : 0x00); break;
                }
            }
            writeFile(path, bytes.data(), bytes.size());
            loadAndCheck(path, &outcome);
        }
        qInfo("glb byte mutations: %d loaded, %d rejected", outcome.loaded, outcome.failed);
        QVERIFY(outcome.loaded > 0 && outcome.failed > 0); // the mutations hit both sides
    }

    void valueMutationsOfJson()
    {
        test::TempDir dir;
        Builder b = richModel(dir);
        const json valid = json::parse(readFile(b.write(dir.path(), "rich", Container::Embedded)));
        std::vector<json::json_pointer> pointers;
        collectPointers(valid, json::json_pointer(), &pointers);
        std::mt19937 rng(7);
        Outcome outcome;
        for (const Container c : {Container::Embedded, Container::Glb})
            for (int iteration = 0; iteration < 500; ++iteration) {
                json doc = c == Container::Embedded ? valid : b.doc;
                std::vector<json::json_pointer> here;
                collectPointers(doc, json::json_pointer(), &here);
                const int edits = 1 + int(rng() % 3);
                for (int e = 0; e < edits; ++e) {
                    const json::json_pointer& p = here[1 + rng() % (here.size() - 1)];
                    if (!doc.contains(p))
                        continue;
                    if (rng() % 5 == 0 && p.parent_pointer() != json::json_pointer() &&
                        doc[p.parent_pointer()].is_object())
                        doc[p.parent_pointer()].erase(p.back());
                    else
                        doc[p] = kInteresting[rng() % kInteresting.size()];
                }
                std::string path;
                if (c == Container::Embedded) {
                    path = dir.file("mutant.gltf");
                    const std::string text = doc.dump();
                    writeFile(path, text.data(), text.size());
                } else {
                    Builder m = b;
                    m.doc = doc;
                    path = m.write(dir.path(), "mutant", Container::Glb);
                }
                loadAndCheck(path, &outcome);
            }
        qInfo("JSON value mutations: %d loaded, %d rejected", outcome.loaded, outcome.failed);
        QVERIFY(outcome.loaded > 0 && outcome.failed > 0);
    }

    void textMutationsOfGltf()
    {
        test::TempDir dir;
        const std::vector<std::uint8_t> valid = readFile(richModel(dir).write(dir.path(), "rich", Container::Embedded));
        // Mutate inside the JSON structure, not the base64 tail, where most bytes are.
        const std::string text(valid.begin(), valid.end());
        const size_t jsonEnd = text.find("data:");
        std::mt19937 rng(99);
        Outcome outcome;
        const std::string path = dir.file("mutant.gltf");
        const char* alphabet = "{}[]\",:0123456789-.eE ntfrua";
        for (int iteration = 0; iteration < 400; ++iteration) {
            std::string t = text;
            const int edits = 1 + int(rng() % 4);
            for (int e = 0; e < edits; ++e)
                t[rng() % jsonEnd] = alphabet[rng() % std::strlen(alphabet)];
            writeFile(path, t.data(), t.size());
            loadAndCheck(path, &outcome);
        }
        qInfo("JSON text mutations: %d loaded, %d rejected", outcome.loaded, outcome.failed);
        QVERIFY(outcome.loaded > 0 && outcome.failed > 0);
    }
};

QTEST_GUILESS_MAIN(GltfFuzzTest)
#include "test_gltf_fuzz.moc"
