// Loads MaterialX (the WASM build in npm @needle-tools/materialx: MaterialX's core and shader
// generators) with its standard libraries, reads each .mtlx named on the command line, runs the
// document's validate() and generates a GLSL shader for its renderable material. Exit 0 when every
// file validates and generates with no warning from the generator (an unsupported colour space, say),
// 1 otherwise, 2 when it cannot run. Usage:
//   node tests/node/validate_materialx.mjs NODE_MODULES_DIR FILE.mtlx...
import fs from "node:fs";
import path from "node:path";
import { createRequire } from "node:module";
import { pathToFileURL } from "node:url";

const [modules, ...files] = process.argv.slice(2);
if (!modules || files.length === 0) {
    console.error("usage: validate_materialx.mjs NODE_MODULES_DIR FILE...");
    process.exit(2);
}
const bin = path.join(path.resolve(modules), "@needle-tools", "materialx", "bin");
const script = path.join(bin, "JsMaterialXGenShader.js");
if (!fs.existsSync(script)) {
    console.error(`@needle-tools/materialx is not installed under ${modules} (no ${script})`);
    process.exit(2);
}
// The Emscripten loader is written for CommonJS under node: it asks for require and __dirname, which
// an ES module lacks, so they are given to it as globals.
globalThis.require = createRequire(script);
globalThis.__dirname = bin;
globalThis.__filename = script;
const { default: MaterialX } = await import(pathToFileURL(script).href);
let messages = [];
const mx = await MaterialX({
    locateFile: (name) => path.join(bin, name === "JsMaterialXGenShader.data" ? "JsMaterialXGenShader.data.txt" : name),
    print: (text) => messages.push(text),
    printErr: (text) => messages.push(text),
});

const generator = mx.GlslShaderGenerator.create();
const context = new mx.GenContext(generator);
const stdlib = mx.loadStandardLibraries(context);
let failed = 0;
for (const file of files) {
    messages = [];
    const problems = [];
    let fragmentLines = 0;
    try {
        const doc = mx.createDocument();
        doc.setDataLibrary(stdlib);
        await mx.readFromXmlString(doc, fs.readFileSync(file, "utf8"), path.dirname(path.resolve(file)));
        const validation = {};
        if (!doc.validate(validation))
            problems.push(`validate(): ${validation.message.trim()}`);
        const element = mx.findRenderableElement(doc);
        if (!element) {
            problems.push("no renderable element (surfacematerial with a shader)");
        } else {
            const shader = generator.generate(element.getNamePath(), element, context);
            const pixel = shader ? shader.getSourceCode("pixel") : "";
            fragmentLines = pixel.split("\n").length;
            if (!pixel.includes("void main"))
                problems.push("the generated fragment shader has no main()");
        }
    } catch (e) {
        problems.push(`exception: ${typeof e === "number" ? mx.getExceptionMessage?.(e) ?? e : e}`);
    }
    for (const text of messages)
        problems.push(`MaterialX says: ${text}`);
    console.log(`${file}: ${problems.length ? "FAILED" : "valid"}, GLSL fragment shader of ${fragmentLines} lines ` +
                `(MaterialX ${mx.getVersionString()})`);
    for (const p of problems)
        console.log(`  ${p}`);
    if (problems.length)
        ++failed;
}
console.log(`${files.length - failed} passed, ${failed} failed`);
process.exit(failed ? 1 : 0);
