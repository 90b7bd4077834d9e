#!/usr/bin/env node
// Validates glTF/GLB files with the Khronos glTF-Validator and prints a short report per file.
// Usage: node validate_gltf.mjs FILE... [--max-warnings N]
// Exit status: 0 when every file has no errors (and at most N warnings when given), 1 when some
// file fails, 2 on bad usage or an unreadable file.
import { readFile } from 'node:fs/promises';
import path from 'node:path';
import { validateBytes, version } from 'gltf-validator';

const args = process.argv.slice(2);
let maxWarnings = Infinity;
const files = [];
for (let i = 0; i < args.length; ++i) {
  if (args[i] === '--max-warnings') maxWarnings = Number(args[++i]);
  else files.push(args[i]);
}
if (files.length === 0 || Number.isNaN(maxWarnings)) {
  console.error('usage: node validate_gltf.mjs FILE... [--max-warnings N]');
  process.exit(2);
}

let failed = false;
for (const file of files) {
  let bytes;
  try {
    bytes = new Uint8Array(await readFile(file));
  } catch (e) {
    console.error(`${file}: can't read (${e.message})`);
    process.exit(2);
  }
  // External resources are not followed: Posable writes self-contained GLB files.
  const report = await validateBytes(bytes, {
    uri: path.basename(file),
    maxIssues: 200,
    externalResourceFunction: (uri) => Promise.reject(new Error(`external resource ${uri}`)),
  });
  const issues = report.issues;
  console.log(`${file}: ${issues.numErrors} errors, ${issues.numWarnings} warnings, ` +
              `${issues.numInfos} infos, ${issues.numHints} hints (validator ${version()})`);
  for (const m of issues.messages) {
    if (m.severity <= 1) {
      const kind = m.severity === 0 ? 'error' : 'warning';
      console.log(`  ${kind} ${m.code} at ${m.pointer ?? m.offset ?? '?'}: ${m.message}`);
    }
  }
  if (issues.numErrors > 0 || issues.numWarnings > maxWarnings) failed = true;
}
process.exit(failed ? 1 : 0);
