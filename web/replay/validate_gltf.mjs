// The Khronos glTF validator on one file: node validate_gltf.mjs FILE.glb.
// Prints the report's counts and its errors and warnings; exit status 1 if
// the file has errors or warnings, 2 if it cannot be read.
import validator from 'gltf-validator';
import {readFileSync} from 'node:fs';

const file = process.argv[2];
let bytes;
try {
  bytes = new Uint8Array(readFileSync(file));
} catch (e) {
  console.error(`${file}: ${e.message}`);
  process.exit(2);
}
const report = await validator.validateBytes(bytes);
const issues = report.issues;
console.log(`${file}: ${issues.numErrors} errors, ${issues.numWarnings} warnings, ` +
            `${issues.numInfos} infos, ${issues.numHints} hints`);
for (const m of issues.messages.filter((m) => m.severity <= 1)) {
  console.log(`  ${m.severity === 0 ? 'error' : 'warning'} ${m.code} at ${m.pointer}: ${m.message}`);
}
process.exit(issues.numErrors + issues.numWarnings > 0 ? 1 : 0);
