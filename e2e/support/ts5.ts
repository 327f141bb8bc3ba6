// A .cob in the style of real trueSpace 5 ASCII files (PolH/Mat1 V0.06, ShBx V0.03): a blank
// after the counted texture path, `Axes` as a `Transform` block owning a `Unit`, and a BitM
// thumbnail whose hex an editor wrapped at 2048 characters (a break inside a byte). The model
// is a cube; the thumbnail shows a square of `thumbnail` colour on trueSpace's grey.
import { deflateSync } from 'node:zlib';

export type Rgb = [number, number, number];

function hex(bytes: Uint8Array): string {
  return Array.from(bytes, (b) => b.toString(16).padStart(2, '0') + ' ').join('');
}

function wrap(text: string, width: number): string {
  const lines: string[] = [];
  for (let i = 0; i < text.length; i += width) lines.push(text.slice(i, i + width));
  return lines.join('\n');
}

/** BITMAPINFOHEADER + zlib of bottom-up BGR rows, 94 x 94, as trueSpace stores its thumbnail. */
function thumbnailChunk(colour: Rgb): string {
  const side = 94;
  const stride = (side * 3 + 3) & ~3;
  const raw = new Uint8Array(stride * side);
  for (let y = 0; y < side; y++) {
    for (let x = 0; x < side; x++) {
      const inside = x >= 24 && x < 70 && y >= 24 && y < 70;
      const [r, g, b] = inside ? colour : [128, 128, 128];
      raw.set([b, g, r], y * stride + x * 3);
    }
  }
  const zipped = deflateSync(raw);
  const header = new Uint8Array(40);
  const view = new DataView(header.buffer);
  view.setUint32(0, 40, true);
  view.setInt32(4, side, true);
  view.setInt32(8, side, true);
  view.setUint16(12, 1, true);
  view.setUint16(14, 24, true);
  view.setUint32(20, raw.length, true);
  return `ThumbNailHdrSize 40\nThumbHeader:${hex(header)}\nColorBufSize ${raw.length}\nColorBufZipSize ${zipped.length}\n`
    + `ZippedThumbnail:${wrap(hex(zipped), 2047)}\n`;
}

function cube(): string {
  const v = [[-1, -1, -1], [1, -1, -1], [1, 1, -1], [-1, 1, -1], [-1, -1, 1], [1, -1, 1], [1, 1, 1], [-1, 1, 1]];
  const faces = [[0, 3, 2, 1], [4, 5, 6, 7], [0, 1, 5, 4], [1, 2, 6, 5], [2, 3, 7, 6], [3, 0, 4, 7]];
  const f = (n: number) => n.toFixed(6);
  let s = 'Name Tech Cube,1\ncenter 0 0 0\nx axis 1 0 0\ny axis 0 1 0\nz axis 0 0 1\nTransform\n1 0 0 0\n0 1 0 0\n0 0 1 0\n0 0 0 1\n';
  s += `World Vertices 8\n${v.map((p) => p.map(f).join(' ')).join('\n')}\n`;
  s += `Texture Vertices 4\n0.000000 0.000000\n1.000000 0.000000\n1.000000 1.000000\n0.000000 1.000000\n`;
  s += `Faces 6\n${faces.map((q) => `Face verts 4 flags 0 mat 0\n${q.map((i, k) => `<${i},${k}> `).join('')}`).join('\n')}\n`;
  return s + 'DrawFlags 0\nRadiosity Quality: 0\n';
}

/**
 * The file; `material` is the Mat1 colour (0..255), the texture it names is `tech01.bmp`.
 * `edit` changes a chunk's body (given its header) as a hand edit would; `crlf` makes it the copy
 * a text conversion leaves.
 */
export function ts5File(thumbnail: Rgb, material: Rgb, edit: (head: string, body: string) => string = (_, b) => b, crlf = false): Uint8Array {
  const rgb = material.map((c) => String(Number((c / 255).toPrecision(6)))).join(',');
  const path = 'D:\\Source\\T3dcodeII\\tech01.bmp';
  const chunks: [string, string][] = [
    ['BitM V0.01 Id 0 Parent 0', thumbnailChunk(thumbnail)],
    ['PolH V0.06 Id 1001 Parent 0', cube()],
    ['Axes V0.01 Id 1003 Parent 1001', 'Transform\n1 0 0 0\n0 1 0 0\n0 0 1 0\n0 0 0 1\n'],
    ['Unit V0.01 Id 1004 Parent 1003', 'Units 2\n'],
    ['Mat1 V0.06 Id 1005 Parent 1001', `mat# 0\nshader: phong  facet: faceted\nrgb ${rgb}\nalpha 1  ka 0.1  ks 0.1  exp 0  ior 1\n`
      + `texture: ${path.length}${path} \noffset 0,0 repeats 1,1 flags 2\n`],
  ];
  let text = 'Caligari V00.01ALH             \n';
  for (const [head, original] of chunks) {
    const body = edit(head, original);
    text += `${head} Size ${String(body.length + 1).padStart(8, '0')}\n${body}`;
  }
  text += 'END  V1.00 Id 0 Parent 0 Size        0';
  return new TextEncoder().encode(crlf ? text.replace(/\n/g, '\r\n') : text);
}

/** A 24-bit BMP of one colour (bottom-up rows padded to 4 bytes). */
export function bmp(colour: Rgb, side = 16): Uint8Array {
  const stride = (side * 3 + 3) & ~3;
  const out = new Uint8Array(54 + stride * side);
  const view = new DataView(out.buffer);
  out.set([0x42, 0x4d]);
  view.setUint32(2, out.length, true);
  view.setUint32(10, 54, true);
  view.setUint32(14, 40, true);
  view.setInt32(18, side, true);
  view.setInt32(22, side, true);
  view.setUint16(26, 1, true);
  view.setUint16(28, 24, true);
  view.setUint32(34, stride * side, true);
  for (let y = 0; y < side; y++) {
    for (let x = 0; x < side; x++) out.set([colour[2], colour[1], colour[0]], 54 + y * stride + x * 3);
  }
  return out;
}

/** Hue (degrees) and saturation (0..1) of a colour. */
export function hueOf([r, g, b]: Rgb): { hue: number; saturation: number } {
  const max = Math.max(r, g, b);
  const min = Math.min(r, g, b);
  const d = max - min;
  if (d === 0) return { hue: 0, saturation: 0 };
  let hue = max === r ? ((g - b) / d) % 6 : max === g ? (b - r) / d + 2 : (r - g) / d + 4;
  hue *= 60;
  if (hue < 0) hue += 360;
  return { hue, saturation: max === 0 ? 0 : d / max };
}

/** Whether the model on screen shows what the thumbnail shows: both coloured, hues close. */
export function coloursAgree(model: Rgb, thumbnail: Rgb, tolerance = 25): boolean {
  const a = hueOf(model);
  const b = hueOf(thumbnail);
  const apart = Math.min(Math.abs(a.hue - b.hue), 360 - Math.abs(a.hue - b.hue));
  return a.saturation > 0.25 && b.saturation > 0.25 && apart <= tolerance;
}
