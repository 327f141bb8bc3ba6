// The codec's structure checks through the WASM face, as the viewer would show them: the corpus
// and the sample have none; a mesh whose faces use a material no Mat1 defines has one, with its
// chunk and line.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { corpusFiles, Document, label, open } from './wasm.mjs';

test('intact corpus files and the sample have no structure problems', () => {
  for (const path of corpusFiles()) {
    assert.deepEqual(JSON.parse(open(path).problems_json()), [], label(path));
  }
  assert.deepEqual(JSON.parse(Document.sample().problems_json()), []);
});

test('a face that uses an undefined material is a problem named by its chunk and line', () => {
  const body = 'Name Tri\ncenter 0 0 0\nx axis 1 0 0\ny axis 0 1 0\nz axis 0 0 1\nTransform\n1 0 0 0\n0 1 0 0\n0 0 1 0\n0 0 0 1\n'
    + 'World Vertices 3\n0 0 0\n1 0 0\n0 1 0\nTexture Vertices 1\n0 0\nFaces 1\nFace verts 3 flags 0 mat 3\n<0,0> <1,0> <2,0> \nDrawFlags 0\n';
  const text = `Caligari V00.01ALH             \nPolH V0.08 Id 1 Parent 0 Size ${String(body.length + 1).padStart(8, '0')}\n${body}END  V1.00 Id 0 Parent 0 Size        0`;
  const doc = Document.open('tri.cob', new TextEncoder().encode(text));
  const problems = JSON.parse(doc.problems_json());
  assert.equal(problems.length, 1, JSON.stringify(problems));
  assert.deepEqual(problems[0].chunk, { type: 'PolH', id: 1 });
  assert.equal(problems[0].line, 2);
  assert.match(problems[0].message, /^tri\.cob: chunk PolH id 1 at line 2: 1 faces .* use material 3/);
});
