// Damaged copies of every corpus file, made here from a fixed seed, through the real WASM build
// (a 32-bit target, where a damaged count's product overflows sooner than in the native tests):
// bytes flipped, zeroed, lost and added, and a 2 KiB sector zeroed, as bad media and bad copies
// leave files. Each copy must open (or be refused with a coded error naming the file), convert
// to glTF the Khronos validator accepts, and export back in its own flavour byte for byte; none
// may trap the module.
import test from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { corpusFiles, label, Document } from './wasm.mjs';
import { validate } from './validator.mjs';

/** xorshift32: the same copies on every run and machine. */
function rng(seed) {
  let s = seed >>> 0 || 1;
  return (n) => {
    s ^= s << 13;
    s >>>= 0;
    s ^= s >>> 17;
    s ^= s << 5;
    s >>>= 0;
    return s % n;
  };
}

const DAMAGE = {
  flip: (b, at) => { b[at] ^= 1 << (at % 8); return b; },
  zero: (b, at) => { b.fill(0, at, at + 16); return b; },
  lose: (b, at) => Buffer.concat([b.subarray(0, at), b.subarray(at + 9)]),
  add: (b, at) => Buffer.concat([b.subarray(0, at), Buffer.from('cobweb!'), b.subarray(at)]),
  sector: (b, at) => { b.fill(0, at, at + 2048); return b; },
};

function copies() {
  const out = [];
  const next = rng(0x5eed);
  for (const path of corpusFiles()) {
    const clean = readFileSync(path);
    for (const [kind, damage] of Object.entries(DAMAGE)) {
      for (let k = 0; k < 2; k++) {
        // Past the 32-byte file header: the header's own damage is the error tests' subject.
        const at = 32 + next(clean.length - 32 - 16);
        out.push({ name: `${label(path).replace(/\//g, '_')}.${kind}${k}@${at}`, bytes: damage(Buffer.from(clean), at) });
      }
    }
  }
  return out;
}

test('damaged copies of every corpus file open or are refused with a code, and never trap', async () => {
  let opened = 0;
  for (const { name, bytes } of copies()) {
    let doc;
    try {
      doc = Document.open(name, bytes);
    } catch (e) {
      const err = JSON.parse(e.message);
      assert.equal(err.file, name, `${name}: the error names the file`);
      assert.ok(err.code, `${name}: a coded error, not a trap: ${e.message}`);
      continue;
    }
    opened += 1;
    await validate(doc.glb(), `${name}.glb`);
    const flavour = JSON.parse(doc.info_json()).flavour;
    assert.ok(Buffer.from(doc.export(flavour)).equals(bytes), `${name}: exported back byte for byte`);
    doc.free();
  }
  assert.ok(opened >= 75, `${opened} of 80 copies opened`);
});
