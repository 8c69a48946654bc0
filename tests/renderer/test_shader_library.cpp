// The shader library: #include with #line, errors that name the real file and line, permutations
// cached by key (equal define sets share a program, different ones do not).
#include "support/test_support.h"

#include "gl/shader_library.h"
#include "render/program_variant.h"

#include <QTest>

#include <map>
#include <set>

using namespace lookbench;

namespace {
ShaderLibrary::SourceLoader loaderFor(std::map<std::string, std::string> files)
{
    return [files](const std::string& path) -> std::optional<std::string> {
        auto it = files.find(path);
        if (it == files.end())
            return std::nullopt;
        return it->second;
    };
}

const std::map<std::string, std::string> kFiles = {
    {"common/math.glsl", "float twice(float x) { return 2.0 * x; }\n"},
    {"common/broken.glsl", "float ok() { return 1.0; }\nfloat broken() { return undefinedThing; }\n"},
    {"pass/good.comp.glsl",
     "#include \"../common/math.glsl\"\nlayout(local_size_x = 1) in;\nlayout(std430, binding = 0) buffer B { float v[]; };\n"
     "void main() {\n#ifdef USE_TWICE\n  v[0] = twice(v[0]);\n#else\n  v[0] = v[0];\n#endif\n}\n"},
    {"pass/bad_include.comp.glsl", "layout(local_size_x = 1) in;\n\n#include \"../common/broken.glsl\"\nvoid main() {}\n"},
    {"pass/missing.comp.glsl", "layout(local_size_x = 1) in;\n#include \"nope.glsl\"\nvoid main() {}\n"},
    {"pass/recursive.comp.glsl", "#include \"recursive.comp.glsl\"\n"},
};
} // namespace

class ShaderLibraryTest : public QObject {
    Q_OBJECT
    std::unique_ptr<HeadlessContext> m_context;

private slots:
    void initTestCase() { m_context = test::requireContext(); }
    void cleanupTestCase() { m_context.reset(); }

    void includesEmitLineDirectives()
    {
        ShaderLibrary library(loaderFor(kFiles));
        const auto pre = library.preprocess("pass/good.comp.glsl", {{"USE_TWICE", "1"}});
        QVERIFY(pre.text.rfind("#version 450 core\n#define USE_TWICE 1\n#line 1 0\n", 0) == 0);
        QCOMPARE(pre.fileNames, (std::vector<std::string>{"pass/good.comp.glsl", "common/math.glsl"}));
        // After the included file, numbering resumes at the including file's next line.
        QVERIFY(pre.text.find("#line 1 1\nfloat twice") != std::string::npos);
        QVERIFY(pre.text.find("#line 2 0\nlayout(local_size_x") != std::string::npos);
    }

    void compileErrorsNameFileAndLine()
    {
        ShaderLibrary library(loaderFor(kFiles));
        try {
            library.compute("pass/bad_include.comp.glsl");
            QFAIL("a shader using an undefined identifier compiled");
        } catch (const ShaderError& e) {
            const QString message = e.what();
            // Line 2 of common/broken.glsl holds the error; Mesa and NVIDIA formats are both rewritten.
            QVERIFY2(message.contains("common/broken.glsl:2"), qPrintable(message));
        }
    }

    void missingAndRecursiveIncludesAreErrors()
    {
        ShaderLibrary library(loaderFor(kFiles));
        try {
            library.compute("pass/missing.comp.glsl");
            QFAIL("missing include accepted");
        } catch (const ShaderError& e) {
            QCOMPARE(QString(e.what()), QString("pass/missing.comp.glsl:2: #include file not found: nope.glsl"));
        }
        try {
            library.compute("pass/recursive.comp.glsl");
            QFAIL("recursive include accepted");
        } catch (const ShaderError& e) {
            QVERIFY2(QString(e.what()).contains("recursive #include"), e.what());
        }
        QVERIFY_THROWS_EXCEPTION(ShaderError, library.compute("pass/no_such_file.comp.glsl"));
    }

    void permutationsAreCachedByKey()
    {
        ShaderLibrary library(loaderFor(kFiles));
        const GLuint plain = library.compute("pass/good.comp.glsl");
        QCOMPARE(library.compiledProgramCount(), size_t(1));
        QCOMPARE(library.compute("pass/good.comp.glsl"), plain);
        const GLuint twice = library.compute("pass/good.comp.glsl", {{"USE_TWICE", "1"}});
        QVERIFY(twice != plain);
        QCOMPARE(library.compute("pass/good.comp.glsl", {{"USE_TWICE", "1"}}), twice);
        QCOMPARE(library.compiledProgramCount(), size_t(2));
        QVERIFY(library.anyProgramDefines("USE_TWICE"));
        QVERIFY(!library.anyProgramDefines("HAS_HEIGHT_MAP"));
    }

    // The embedded table holds every shaders/*.glsl file under its path relative to shaders/.
    void embeddedShadersAreFound()
    {
        QVERIFY(embeddedShader("ibl/prefilter.comp.glsl").has_value());
        QVERIFY(embeddedShader("common/brdf.glsl")->find("distributionGgx") != std::string::npos);
        QVERIFY(!embeddedShader("ibl/none.glsl").has_value());
    }

    // Every sampler of the material program has a texture unit of its own: with every feature on,
    // real time and reference, no two active samplers share a unit (two features that did would read
    // each other's texture), and every unit is one the GL has.
    void pbrSamplersHaveUnitsOfTheirOwn_data()
    {
        QTest::addColumn<bool>("reference");
        QTest::newRow("real time") << false;
        QTest::newRow("reference") << true;
    }
    void pbrSamplersHaveUnitsOfTheirOwn()
    {
        QFETCH(bool, reference);
        ShaderLibrary library;
        render::ProgramVariant v;
        v.features = ShaderKey::fromBits(std::uint32_t((std::uint64_t(1) << kShaderFeatureBits) - 1u) &
                                         ~std::uint32_t(ShaderFeature::AlphaBlend));
        v.extraPointLights = 1;
        v.referenceIbl = reference;
        const GLuint program = library.program(v.stages(), v.defines());
        GLint units = 0;
        glGetIntegerv(GL_MAX_TEXTURE_IMAGE_UNITS, &units);
        GLint count = 0;
        glGetProgramInterfaceiv(program, GL_UNIFORM, GL_ACTIVE_RESOURCES, &count);
        std::map<GLint, std::string> byUnit;
        int samplers = 0;
        for (GLint i = 0; i < count; ++i) {
            const GLenum props[] = {GL_TYPE, GL_LOCATION, GL_BLOCK_INDEX};
            GLint values[3] = {};
            glGetProgramResourceiv(program, GL_UNIFORM, GLuint(i), 3, props, 3, nullptr, values);
            char name[128] = {};
            glGetProgramResourceName(program, GL_UNIFORM, GLuint(i), sizeof name, nullptr, name);
            const bool sampler = (values[0] >= GL_SAMPLER_1D && values[0] <= GL_SAMPLER_2D_SHADOW) ||
                                 (values[0] >= GL_SAMPLER_1D_ARRAY && values[0] <= GL_SAMPLER_CUBE_SHADOW) ||
                                 (values[0] >= GL_INT_SAMPLER_1D && values[0] <= GL_UNSIGNED_INT_SAMPLER_2D_ARRAY);
            if (!sampler || values[1] < 0 || values[2] != -1)
                continue;
            GLint unit = -1;
            glGetUniformiv(program, values[1], &unit);
            ++samplers;
            QVERIFY2(unit >= 0 && unit < units, name);
            const auto [at, fresh] = byUnit.emplace(unit, name);
            QVERIFY2(fresh, qPrintable(QString("%1 and %2 share texture unit %3").arg(at->second.c_str(), name).arg(unit)));
        }
        qInfo("%d active samplers on %zu units (the GL has %d)", samplers, byUnit.size(), units);
        QVERIFY(samplers >= 10);
        // Uniform blocks and storage blocks likewise: one binding point each.
        for (const GLenum interface : {GL_UNIFORM_BLOCK, GL_SHADER_STORAGE_BLOCK}) {
            GLint blocks = 0;
            glGetProgramInterfaceiv(program, interface, GL_ACTIVE_RESOURCES, &blocks);
            std::map<GLint, std::string> byBinding;
            for (GLint i = 0; i < blocks; ++i) {
                const GLenum prop = GL_BUFFER_BINDING;
                GLint binding = -1;
                glGetProgramResourceiv(program, interface, GLuint(i), 1, &prop, 1, nullptr, &binding);
                char name[128] = {};
                glGetProgramResourceName(program, interface, GLuint(i), sizeof name, nullptr, name);
                const auto [at, fresh] = byBinding.emplace(binding, name);
                QVERIFY2(fresh, qPrintable(QString("%1 and %2 share binding %3").arg(at->second.c_str(), name).arg(binding)));
            }
            qInfo("%d %s blocks on distinct bindings", blocks, interface == GL_UNIFORM_BLOCK ? "uniform" : "storage");
        }
    }
};

QTEST_GUILESS_MAIN(ShaderLibraryTest)
#include "test_shader_library.moc"
