// node validate_gltf.js FILE... : the Khronos glTF Validator (npm gltf-validator, pinned in
// package-lock.json) on each file, one JSON line per file:
// {"file", "validator", "errors", "warnings", "infos", "hints", "messages": [{code, severity,
// message, pointer}], "info": {...}} (severity 0 error, 1 warning, 2 info, 3 hint).
'use strict';
const fs = require('fs');
const validator = require('gltf-validator');

(async () => {
  for (const file of process.argv.slice(2)) {
    const report = await validator.validateBytes(new Uint8Array(fs.readFileSync(file)), {
      uri: file,
      maxIssues: 200,
      externalResourceFunction: (uri) => Promise.reject(new Error('no external resources: ' + uri)),
    });
    const issues = report.issues;
    console.log(JSON.stringify({
      file,
      validator: report.validatorVersion,
      errors: issues.numErrors,
      warnings: issues.numWarnings,
      infos: issues.numInfos,
      hints: issues.numHints,
      messages: issues.messages.map((m) => ({
        code: m.code, severity: m.severity, message: m.message, pointer: m.pointer,
      })),
      info: report.info,
    }));
  }
})().catch((e) => {
  console.error('validate_gltf.js: ' + (e && e.stack || e));
  process.exit(1);
});
