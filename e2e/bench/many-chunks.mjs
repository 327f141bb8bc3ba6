// Benchmark inputs (not a test): ASCII files of very many chunks, for first-frame.mjs.
//
//   node e2e/bench/many-chunks.mjs <folder>
//
// Writes, into <folder>:
//   objects-2000.cob, objects-20000.cob  N tetrahedra (PolH, Unit, Mat1 of its own colour, ShBx)
//                                        under one Grou: a scene of many objects
//   layers-40000.cob                     one tetrahedron and 40,000 OLay chunks at the top: a
//                                        chunk tree of 40,002 rows, all shown
//   stale-130000.cob                     one tetrahedron and 130,000 Units whose Size is a byte
//                                        short: 130,000 stale-size warnings
// then: node e2e/bench/first-frame.mjs <folder>/objects-2000.cob 3
import { mkdirSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';

const folder = process.argv[2];
if (!folder) {
  console.error('usage: node e2e/bench/many-chunks.mjs <folder>');
  process.exit(2);
}
mkdirSync(folder, { recursive: true });

/** A chunk whose Size is its body's length, as trueSpace counts it (one more than the bytes). */
const chunk = (type, version, id, parent, body, short = false) =>
  `${type} V${version} Id ${id} Parent ${parent} Size ${String(body.length + (short ? 0 : 1)).padStart(8, '0')}\n${body}`;

function tetrahedron(name, x, y) {
  return `Name ${name}\ncenter ${x} ${y} 0\nx axis 1 0 0\ny axis 0 1 0\nz axis 0 0 1\nTransform\n1 0 0 ${x}\n0 1 0 ${y}\n0 0 1 0\n0 0 0 1\n`
    + 'World Vertices 4\n0 0 0\n1 0 0\n0 1 0\n0 0 1\nTexture Vertices 1\n0 0\nFaces 4\n'
    + ['<0,0> <2,0> <1,0> ', '<0,0> <1,0> <3,0> ', '<0,0> <3,0> <2,0> ', '<1,0> <2,0> <3,0> '].map((c) => `Face verts 3 flags 0 mat 0\n${c}\n`).join('')
    + 'DrawFlags 0\n';
}

const HEADER = 'Caligari V00.01ALH             \n';
const END = 'END  V1.00 Id 0 Parent 0 Size        0';

function objects(n) {
  const parts = [HEADER, chunk('Grou', '0.01', 1, 0, 'Name Many\ncenter 0 0 0\nx axis 1 0 0\ny axis 0 1 0\nz axis 0 0 1\nTransform\n1 0 0 0\n0 1 0 0\n0 0 1 0\n0 0 0 1\n')];
  for (let k = 0; k < n; k++) {
    const id = 10 + 4 * k;
    const [r, g, b] = [(k * 37) % 255, (k * 91) % 255, (k * 13) % 255].map((c) => (c / 255).toFixed(4));
    parts.push(
      chunk('PolH', '0.08', id, 1, tetrahedron(`Tet,${k}`, (k % 200) * 3, Math.floor(k / 200) * 3)),
      chunk('Unit', '0.01', id + 1, id, 'Units 2\n'),
      chunk('Mat1', '0.08', id + 2, id, `mat# 0\nshader: phong  facet: auto40\nrgb ${r},${g},${b}\nalpha 1  ka 0.1  ks 0.1  exp 0  ior 1\n`),
      chunk('ShBx', '0.04', id + 3, id + 2, 'Shader class: color\nShader name: "plain color" (plain)\nNumber of parameters: 1\ncolour: color (88, 111, 232)\nFlags: 3\n'),
    );
  }
  parts.push(END);
  return parts.join('');
}

function oneObjectAnd(n, extra) {
  const parts = [HEADER, chunk('PolH', '0.08', 1, 0, tetrahedron('Tet', 0, 0))];
  for (let i = 0; i < n; i++) parts.push(extra(i + 2));
  parts.push(END);
  return parts.join('');
}

const files = {
  'objects-2000.cob': objects(2000),
  'objects-20000.cob': objects(20000),
  'layers-40000.cob': oneObjectAnd(40000, (id) => chunk('OLay', '0.01', id, 0, 'Layer Index 32767\nShow Notebook 0\nObject Mode Off 0\n')),
  'stale-130000.cob': oneObjectAnd(130000, (id) => chunk('Unit', '0.01', id, 1, 'Units 2\n', true)),
};
for (const [name, text] of Object.entries(files)) {
  writeFileSync(join(folder, name), text);
  console.log(`${join(folder, name)}: ${text.length} bytes`);
}
