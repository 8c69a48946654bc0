// Runs the Khronos glTF Validator (npm gltf-validator) on each file named on the command line and
// prints every issue it reports. Exit 0 when no file has an error or a warning (infos and hints are
// printed, not counted), 1 otherwise, 2 when it cannot run. Usage:
//   node tests/node/validate_gltf.mjs NODE_MODULES_DIR FILE.gltf|FILE.glb...
import fs from "node:fs";
import path from "node:path";
import { createRequire } from "node:module";

const [modules, ...files] = process.argv.slice(2);
if (!modules || files.length === 0) {
    console.error("usage: validate_gltf.mjs NODE_MODULES_DIR FILE...");
    process.exit(2);
}
const require = createRequire(path.join(path.resolve(modules), "index.js"));
let validator;
try {
    validator = require("gltf-validator");
} catch (e) {
    console.error(`gltf-validator is not installed under ${modules}: ${e.message}`);
    process.exit(2);
}

const severities = ["error", "warning", "info", "hint"];
let failed = 0;
for (const file of files) {
    const full = path.resolve(file);
    const report = await validator.validateBytes(new Uint8Array(fs.readFileSync(full)), {
        uri: path.basename(full),
        maxIssues: 0,
        externalResourceFunction: (uri) =>
            new Promise((resolve, reject) => {
                fs.readFile(path.resolve(path.dirname(full), decodeURIComponent(uri)), (err, data) =>
                    err ? reject(err.toString()) : resolve(new Uint8Array(data)));
            }),
    });
    const issues = report.issues;
    console.log(`${file}: ${issues.numErrors} errors, ${issues.numWarnings} warnings, ${issues.numInfos} infos, ` +
                `${issues.numHints} hints (gltf-validator ${report.validatorVersion})`);
    for (const m of issues.messages)
        console.log(`  ${severities[m.severity] ?? m.severity} ${m.code} at ${m.pointer ?? "(file)"}: ${m.message}`);
    if (issues.numErrors > 0 || issues.numWarnings > 0)
        ++failed;
}
console.log(`${files.length - failed} passed, ${failed} failed`);
process.exit(failed ? 1 : 0);
