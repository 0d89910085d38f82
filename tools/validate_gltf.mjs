// Validate one glTF / GLB file with the Khronos glTF validator and print its JSON report.
// Usage: node validate_gltf.mjs FILE [--max-issues N]
// Exit code: 0 when the report has no errors, 1 when it has some, 2 when the file cannot be read
// or the validator cannot parse it at all.
import { readFile } from "node:fs/promises";
import { basename } from "node:path";
import validator from "gltf-validator";

const args = process.argv.slice(2);
if (args.length < 1 || args.length > 3) {
  process.stderr.write("usage: node validate_gltf.mjs FILE [--max-issues N]\n");
  process.exit(2);
}
const file = args[0];
const maxIssues = args[1] === "--max-issues" ? Number(args[2]) : 200;

let bytes;
try {
  bytes = new Uint8Array(await readFile(file));
} catch (error) {
  process.stderr.write(`validate_gltf: cannot read ${file}: ${error.message}\n`);
  process.exit(2);
}
try {
  const report = await validator.validateBytes(bytes, { uri: basename(file), maxIssues });
  process.stdout.write(JSON.stringify(report, null, 2) + "\n");
  process.exit(report.issues.numErrors > 0 ? 1 : 0);
} catch (error) {
  process.stderr.write(`validate_gltf: validator rejected ${file}: ${error}\n`);
  process.exit(2);
}
