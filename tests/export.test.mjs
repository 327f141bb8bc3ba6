// Exports from the WASM build are the codec's lossless round trips.
import test from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { corpusFiles, label, Document } from './wasm.mjs';

const reopen = (name, bytes) => Document.open(name, bytes);

for (const path of corpusFiles()) {
  const original = readFileSync(path);
  const isBinary = original[15] === 'B'.charCodeAt(0);
  test(`${label(path)}: binary export, ASCII export and back agree`, () => {
    const doc = reopen(label(path), original);
    const binary = doc.export('binary');
    if (isBinary) assert.ok(Buffer.from(binary).equals(original), 'binary → binary is byte-identical');
    const ascii = doc.export('ascii');
    assert.equal(Buffer.from(ascii).subarray(0, 16).toString('latin1'), 'Caligari V00.01A');
    const binaryAgain = reopen('again.cob', ascii).export('binary');
    assert.ok(Buffer.from(binaryAgain).equals(Buffer.from(binary)), 'ASCII → binary gives the same binary');
  });
}
