// The Khronos validator over a GLB or .gltf we made: no error or warning among its messages.
import assert from 'node:assert/strict';
import validator from 'gltf-validator';

export async function validate(bytes, name) {
  const report = await validator.validateBytes(new Uint8Array(bytes), {
    uri: name,
    maxIssues: 50,
    externalResourceFunction: () => Promise.reject(new Error('glTF must be self-contained')),
  });
  const issues = report.issues.messages.filter((m) => m.severity <= 1);
  assert.deepEqual(issues, [], `${name}: ${JSON.stringify(issues, null, 1)}`);
  return report;
}
