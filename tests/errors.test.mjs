// The WASM face throws codec errors as JSON with their cause as data (cause, fields, text) beside
// the stable code and the place, so the UI never has to read the message.
import test from 'node:test';
import assert from 'node:assert/strict';
import { thrown, Document } from './wasm.mjs';

const header = (flavour) => new TextEncoder().encode(`Caligari V00.01${flavour}LH             \n`);

test('an unsupported flavour letter comes with what the header holds', () => {
  const err = thrown(() => Document.open('x.cob', header('X')));
  assert.equal(err.code, 'unsupported');
  assert.equal(err.cause, 'format');
  assert.deepEqual(err.fields, { kind: 'unsupported', found: 'X' });
  assert.equal(err.offset, 15);
  assert.equal(err.message, `x.cob: at byte 15: ${err.text}`, 'message is file, place and text');
});

test('a count the chunk cannot hold is a limits error with the count and the room', () => {
  // A PolH V0.08 whose vertex count claims 2^31 in a 1000-byte body.
  const body = new Uint8Array(1000);
  const view = new DataView(body.buffer);
  view.setUint16(2, 4, true);
  body.set(new TextEncoder().encode('Huge'), 4);
  view.setUint32(104, 2 ** 31, true);
  const head = new Uint8Array(20);
  head.set(new TextEncoder().encode('PolH'), 0);
  const h = new DataView(head.buffer);
  h.setUint16(6, 8, true);
  h.setUint32(8, 7, true);
  h.setUint32(16, body.length, true);
  const end = new Uint8Array(20);
  end.set(new TextEncoder().encode('END '), 0);
  end[4] = 1;
  const bytes = new Uint8Array([...header('B'), ...head, ...body, ...end]);
  const err = thrown(() => Document.open('huge.cob', bytes));
  assert.equal(err.code, 'count-too-large');
  assert.equal(err.cause, 'limits');
  assert.equal(err.fields.kind, 'count-too-large');
  assert.equal(err.fields.count, 2 ** 31);
  assert.equal(err.fields.available, 1000 - 108);
  assert.deepEqual(err.chunk, { type: 'PolH', id: 7 });
  assert.ok(err.text.includes('2147483648'), err.text);
});
