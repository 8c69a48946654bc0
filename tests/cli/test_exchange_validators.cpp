// Every built-in preset, and a material using every texture slot, exported by `lookbench export` as
// .gltf, .glb and .mtlx, passes the other side's own checks: the Khronos glTF Validator (0 errors, 0 warnings; infos and hints are printed) and
// MaterialX's document validate() plus GLSL shader generation with its standard libraries. Both run in
// node from tests/node (packaging/install-npm-tools.sh installs them); without node or the packages the
// test exits 77, which ctest reports as skipped, with the reason on stderr.
#include "material/material_json.h"
#include "material/preset_library.h"
#include "support/test_support.h"

#include <OpenImageIO/typedesc.h>
#include <QCoreApplication>
#include <QProcess>
#include <QRegularExpression>
#include <QStandardPaths>
#include <QTest>

#include <cstdio>
#include <filesystem>

using namespace lookbench;
using namespace lookbench::test;
namespace fs = std::filesystem;
using nlohmann::json;

namespace {
constexpr int kSkipped = 77; // SKIP_RETURN_CODE in tests/CMakeLists.txt

QString q(const std::string& s)
{
    return QString::fromStdString(s);
}

QString nodeModules()
{
    return QStringLiteral(LOOKBENCH_NODE_MODULES);
}

// Why the validators cannot run here, or "" when they can.
QString missingTools()
{
    if (QStandardPaths::findExecutable("node").isEmpty())
        return "node is not on PATH (packaging/install-deps.sh installs it)";
    for (const char* package : {"gltf-validator/package.json", "@needle-tools/materialx/package.json"})
        if (!fs::exists(fs::path(nodeModules().toStdString()) / package))
            return QString("%1 is missing under %2 (run packaging/install-npm-tools.sh)").arg(package, nodeModules());
    return {};
}

struct NodeResult {
    int exitCode = -1;
    QString output;
};

NodeResult runNodeScript(const char* script, const QStringList& files)
{
    QProcess node;
    node.setProcessChannelMode(QProcess::MergedChannels);
    node.start(QStandardPaths::findExecutable("node"),
               QStringList{QStringLiteral(LOOKBENCH_NODE_SCRIPTS) + "/" + script, nodeModules()} + files);
    if (!node.waitForFinished(300000))
        node.kill();
    return {node.exitStatus() == QProcess::NormalExit ? node.exitCode() : -1, QString::fromUtf8(node.readAll())};
}

// A material naming a texture in every slot (small RGBA PNGs, lobes on), in `dir`; "" on failure.
std::string allSlotsMaterial(const TempDir& dir)
{
    std::vector<float> px;
    for (int i = 0; i < 8 * 8; ++i)
        px.insert(px.end(), {float(i % 8) / 7.0f, float(i / 8) / 7.0f, 0.5f, 0.75f});
    const std::string folder = dir.file("all_slots_src");
    std::error_code ec;
    fs::create_directories(folder, ec);
    if (!writeImageFile(folder + "/rgba.png", 8, 8, 4, OIIO::TypeDesc::UINT8, px) ||
        !writeImageFile(folder + "/small.png", 4, 4, 4, OIIO::TypeDesc::UINT8, std::vector<float>(4 * 4 * 4, 0.5f)))
        return {};
    json textures = json::object();
    for (size_t i = 0; i < kTextureSlotCount; ++i)
        textures[textureSlotName(TextureSlot(i))] = {{"path", TextureSlot(i) == TextureSlot::Metallic ? "small.png" : "rgba.png"}};
    textures["normal"]["colorSpace"] = "raw";
    textures["roughness"]["channel"] = "a";
    const json material = {{"schemaVersion", 2}, {"name", "All slots"}, {"clearcoat", 1.0}, {"clearcoatRoughness", 0.2},
                           {"sheenColor", {1.0, 0.5, 0.25}}, {"sheenRoughness", 0.5}, {"specular", 0.5},
                           {"specularColor", {1.0, 0.9, 0.8}}, {"iridescence", 1.0}, {"iridescenceIor", 1.4},
                           {"iridescenceThickness", {120.0, 480.0}}, {"uvTiling", {2.0, 2.0}}, {"textures", textures},
                           // On, so the direction and thickness maps are written (glTF drops them at 0).
                           {"anisotropy", 0.6}, {"transmission", 1.0}, {"thickness", 0.5}};
    const std::string path = folder + "/material.json";
    return writeTextFile(path, material.dump(2)) ? path : std::string();
}

// Every built-in preset exported as `extension` into `dir`: the files written (one per preset).
QStringList exportEveryPreset(const TempDir& dir, const std::string& extension, QString* failure)
{
    std::string error;
    const auto presets = builtInPresets(&error);
    if (presets.empty()) {
        *failure = "no built-in presets: " + q(error);
        return {};
    }
    QStringList files;
    // Beside the presets, one material using every texture slot (issue 21's lobe textures and the
    // separate roughness / metallic / occlusion maps with their channels), written here.
    const std::string allSlots = allSlotsMaterial(dir);
    if (allSlots.empty()) {
        *failure = "cannot write the all-slots material";
        return {};
    }
    const std::string slotsOut = dir.file("all_slots" + extension);
    if (const ProcessResult r = runLookbench({"export", "--material", q(allSlots), "--to", q(slotsOut)}); r.exitCode != 0) {
        *failure = "all_slots: " + r.err;
        return {};
    }
    files << q(slotsOut);
    for (const PresetEntry& preset : presets) {
        const std::string out = dir.file(preset.id + extension);
        const ProcessResult r = runLookbench({"export", "--material", q(preset.jsonPath.string()), "--to", q(out)});
        if (r.exitCode != 0) {
            *failure = q(preset.id) + ": " + r.err;
            return {};
        }
        files << q(out);
    }
    return files;
}
} // namespace

class ExchangeValidatorsTest : public QObject {
    Q_OBJECT
  private slots:
    void everyPresetPassesTheGltfValidator()
    {
        TempDir dir;
        QString failure;
        QStringList files = exportEveryPreset(dir, ".gltf", &failure);
        QVERIFY2(failure.isEmpty(), qPrintable(failure));
        files += exportEveryPreset(dir, ".glb", &failure);
        QVERIFY2(failure.isEmpty(), qPrintable(failure));
        const NodeResult r = runNodeScript("validate_gltf.mjs", files);
        std::printf("%s", qPrintable(r.output)); // the validator's infos and hints, for the log
        QVERIFY2(r.exitCode == 0, qPrintable(r.output));
        QVERIFY2(r.output.contains(QString("%1 passed, 0 failed").arg(files.size())), qPrintable(r.output));
    }

    void everyPresetPassesMaterialXValidationAndGeneratesAShader()
    {
        TempDir dir;
        QString failure;
        const QStringList files = exportEveryPreset(dir, ".mtlx", &failure);
        QVERIFY2(failure.isEmpty(), qPrintable(failure));
        // Every image the documents name was copied beside them.
        const QRegularExpression fileInput("name=\"file\" type=\"filename\" value=\"([^\"]+)\"");
        int images = 0;
        for (const QString& file : files) {
            const QString text = q(readFileBytes(file.toStdString()));
            QVERIFY2(text.contains("<open_pbr_surface ") && text.contains("<surfacematerial "), qPrintable(file));
            for (auto it = fileInput.globalMatch(text); it.hasNext(); ++images) {
                const std::string name = it.next().captured(1).toStdString();
                QVERIFY2(fs::path(name).is_relative() && fs::exists(dir.file(name)), name.c_str());
            }
        }
        QVERIFY2(images >= 30, QByteArray::number(images)); // the presets have about two maps each
        const NodeResult r = runNodeScript("validate_materialx.mjs", files);
        std::printf("%s", qPrintable(r.output));
        QVERIFY2(r.exitCode == 0, qPrintable(r.output));
        QVERIFY2(r.output.contains(QString("%1 passed, 0 failed").arg(files.size())), qPrintable(r.output));
    }

    void theValidatorsCatchBrokenFiles()
    {
        // Each check can fail: a glTF whose accessor overruns its buffer, a MaterialX input OpenPBR lacks.
        TempDir dir;
        writeTextFile(
            dir.file("broken.gltf"),
            R"({"asset":{"version":"2.0"},"buffers":[{"byteLength":4,"uri":"data:application/octet-stream;base64,AAAAAA=="}],)"
            R"("bufferViews":[{"buffer":0,"byteLength":4}],"accessors":[{"bufferView":0,"componentType":5126,)"
            R"("count":3,"type":"VEC3"}]})");
        const NodeResult gltf = runNodeScript("validate_gltf.mjs", {q(dir.file("broken.gltf"))});
        QVERIFY2(gltf.exitCode == 1 && gltf.output.contains("0 passed, 1 failed"), qPrintable(gltf.output));
        writeTextFile(dir.file("broken.mtlx"),
                      R"(<?xml version="1.0"?><materialx version="1.39">)"
                      R"(<open_pbr_surface name="SR" type="surfaceshader">)"
                      R"(<input name="no_such_input" type="float" value="1"/></open_pbr_surface>)"
                      R"(<surfacematerial name="M" type="material"><input name="surfaceshader" )"
                      R"(type="surfaceshader" nodename="SR"/></surfacematerial></materialx>)");
        const NodeResult mtlx = runNodeScript("validate_materialx.mjs", {q(dir.file("broken.mtlx"))});
        QVERIFY2(mtlx.exitCode == 1 && mtlx.output.contains("no_such_input"), qPrintable(mtlx.output));
    }
};

int main(int argc, char** argv)
{
    QCoreApplication app(argc, argv);
    if (const QString why = missingTools(); !why.isEmpty()) {
        std::fprintf(stderr, "SKIP: the exchange validators cannot run: %s\n", qPrintable(why));
        return kSkipped;
    }
    ExchangeValidatorsTest test;
    return QTest::qExec(&test, argc, argv);
}

#include "test_exchange_validators.moc"
