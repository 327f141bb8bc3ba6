// A big one-object ASCII trueSpace file, written here by hand (no fixture file on disk): an n×n
// grid of triangles in one PolH, with one material. It exercises what only big files show: a
// long parse inside a single chunk (progress reported from within the face list).
//
// ASCII `Size` is the body length + 1 (FORMAT-NOTES.md); the reader finds chunks by content, so
// this only keeps the file tidy.

const encoder = new TextEncoder();

function chunk(header, body) {
  return `${header} Size ${String(body.length + 1).padStart(8, '0')}\n${body}`;
}

/** The file's bytes and what is in it: `faces` = 2·n² triangles, `vertices` = (n+1)². */
export function gridCob(n) {
  const side = n + 1;
  const lines = [];
  lines.push('Name Grid', 'center 0 0 0', 'x axis 1 0 0', 'y axis 0 1 0', 'z axis 0 0 1', 'Transform',
    '1 0 0 0', '0 1 0 0', '0 0 1 0', '0 0 0 1');
  lines.push(`World Vertices ${side * side}`);
  for (let y = 0; y < side; y++) {
    for (let x = 0; x < side; x++) lines.push(`${(x / n - 0.5).toFixed(6)} ${(y / n - 0.5).toFixed(6)} ${(0.1 * Math.sin(x + y)).toFixed(6)}`);
  }
  lines.push(`Texture Vertices ${side * side}`);
  for (let y = 0; y < side; y++) {
    for (let x = 0; x < side; x++) lines.push(`${(x / n).toFixed(6)} ${(y / n).toFixed(6)}`);
  }
  lines.push(`Faces ${2 * n * n}`);
  for (let y = 0; y < n; y++) {
    for (let x = 0; x < n; x++) {
      const a = y * side + x;
      const b = a + 1;
      const c = a + side;
      const d = c + 1;
      lines.push('Face verts 3 flags 0 mat 0', `<${a},${a}> <${b},${b}> <${d},${d}> `);
      lines.push('Face verts 3 flags 0 mat 0', `<${a},${a}> <${d},${d}> <${c},${c}> `);
    }
  }
  lines.push('DrawFlags 0');
  const polh = `${lines.join('\n')}\n`;
  const material = 'mat# 0\nshader: phong  facet: auto30\nrgb 0.8,0.8,0.8\nalpha 1  ka 0.1  ks 0.5  exp 0.3  ior 1\n';
  const text = 'Caligari V00.01ALH             \n'
    + chunk('PolH V0.08 Id 1 Parent 0', polh)
    + chunk('Unit V0.01 Id 2 Parent 1', 'Units 2\n')
    + chunk('Mat1 V0.08 Id 3 Parent 1', material)
    + 'END  V1.00 Id 0 Parent 0 Size        0';
  return { bytes: encoder.encode(text), faces: 2 * n * n, vertices: side * side };
}
