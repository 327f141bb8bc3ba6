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

// A file laid out by hand: a blank after the first line of every body but the thumbnail's (the
// sizes grown to match). The viewer's read leaves the layout check for later; the export and
// the chunk details must still see every chunk's own text.
function handLaid(bytes) {
  const lines = Buffer.from(bytes).toString('latin1').split(/(?<=\n)/);
  const out = [lines[0]];
  for (let i = 1; i < lines.length; i++) {
    const header = /^(\w[\w ]{3}) V\d+\.\d+ Id \d+ Parent \d+ Size (-?\d+)/.exec(lines[i]);
    if (!header || header[1] === 'BitM' || header[1] === 'END ') {
      out.push(lines[i]);
      continue;
    }
    out.push(lines[i].replace(/Size (-?\d+)/, (_, n) => `Size ${String(Number(n) + 1).padStart(n.length, '0')}`));
    if (i + 1 < lines.length) out.push(lines[++i].replace(/\n$/, ' \n'));
  }
  return Buffer.from(out.join(''), 'latin1');
}

test('a hand-laid ASCII file, viewed first, exports byte for byte and shows its kept text', () => {
  const path = corpusFiles().find((p) => p.endsWith('dwarf_ascii.cob'));
  const bytes = handLaid(readFileSync(path));
  const doc = Document.open('dwarf_hand.cob', bytes);
  assert.ok(doc.glb().length > 1000, 'converted for the view first');
  // A layer chunk: its first line, `Layer Index 0 `, reads the same with the blank (a name's
  // line would not: a trailing blank belongs to the name).
  const layer = JSON.parse(doc.info_json()).chunks.findIndex((c) => c.type === 'OLay');
  assert.ok(layer >= 0, 'the dwarf has a layer chunk');
  const details = JSON.parse(doc.chunk_json(layer));
  assert.match(details.salvaged?.normalised?.[0] ?? '', /as written/, 'the layer chunk is shown as keeping its text');
  assert.ok(Buffer.from(doc.export('ascii')).equals(bytes), 'ASCII export gives the file back as it was');
  // A second document, exported to binary straight after the view: the export checks too.
  const fresh = Document.open('dwarf_hand.cob', bytes);
  fresh.glb();
  fresh.export('binary');
  const notes = JSON.parse(fresh.last_warnings_json()).filter((w) => w.code === 'normalised-chunk');
  assert.ok(notes.some((w) => /OLay/.test(w.message)), `the binary export names the chunks it lays out anew (${notes.length})`);
});

test('an ASCII file with classic Mac OS line breaks (CR alone) opens, and exports as it came', () => {
  // Every `\n` of the ASCII spider made `\r`, as a Mac's text conversion did: refused at the
  // header before; now read as line breaks, the viewer's bytes are the LF form its spans point
  // into, and the ASCII export gives the CR file back byte for byte.
  const path = corpusFiles().find((p) => p.endsWith('spider_4_3_ascii.cob'));
  const lf = readFileSync(path);
  const cr = Buffer.from(lf.map((b) => (b === 10 ? 13 : b)));
  const doc = reopen('spider.mac.cob', cr);
  const info = JSON.parse(doc.info_json());
  assert.ok(info.warnings.some((w) => w.code === 'cr-line-breaks'), JSON.stringify(info.warnings.slice(0, 3)));
  assert.equal(info.chunks.length, JSON.parse(reopen('spider.cob', lf).info_json()).chunks.length);
  assert.ok(Buffer.from(doc.source()).equals(lf), 'the hex view shows the LF form');
  assert.ok(Buffer.from(doc.export('ascii')).equals(cr), 'ASCII export gives the CR file back');
  assert.ok(Buffer.from(doc.export('binary')).equals(Buffer.from(reopen('spider.cob', lf).export('binary'))));
  assert.ok(doc.glb().length > 1000);
});
