// A hand-made cut-out, for the tests of what our OBJs give other readers: a quad whose 32-bit
// TGA is a green disc clear outside, imported from an OBJ into a .cob as another tool would
// hand it over (trueSpace keeps the TGA and shows its alpha as transparency).
import { importOf } from './codec';

/** An 8 × 8 32-bit TGA: a green disc, its outside clear. */
export function leafTga(): Uint8Array {
  const out = new Uint8Array(18 + 8 * 8 * 4);
  Object.assign(out, { 2: 2, 12: 8, 14: 8, 16: 32, 17: 8 });
  for (let y = 0; y < 8; y++) {
    for (let x = 0; x < 8; x++) out.set([30, 170, 40, (x - 3.5) ** 2 + (y - 3.5) ** 2 < 9 ? 255 : 0], 18 + (y * 8 + x) * 4);
  }
  return out;
}

/** The leaf as a .cob (`leaf.cob`) and the TGA it names (`leaf.tga`). */
export function leafModel(): { cob: { name: string; bytes: Uint8Array }; tga: { name: string; bytes: Uint8Array } } {
  const obj = 'mtllib leaf.mtl\nv -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nusemtl leaf\nf 1/1 2/2 3/3 4/4\n';
  const beside = [{ name: 'leaf.mtl', bytes: new TextEncoder().encode('newmtl leaf\nKd 1 1 1\nmap_Kd leaf.tga\n') }, { name: 'leaf.tga', bytes: leafTga() }];
  const [cob, ...images] = importOf('leaf.obj', new TextEncoder().encode(obj), 'binary', beside);
  if (!cob || images.length !== 1 || images[0]!.name !== 'leaf.tga') throw new Error(`the leaf imports as leaf.cob and leaf.tga: ${[cob, ...images].map((f) => f?.name)}`);
  return { cob, tga: images[0]! };
}
