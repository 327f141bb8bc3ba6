// The details panel: the selected chunk's header, its decoded fields, and its bytes as hex
// (open by default for chunks the codec keeps as raw bytes). Everything is set as text.
import type { ChunkInfo, ChunkResult } from '../codec/protocol';
import { hexDump } from './hex';
import { formatSize } from './tree';

const MAX_ITEMS = 24;

export class ChunkDetails {
  constructor(private readonly root: HTMLElement) {}

  clear(message = 'Select a chunk to see its fields.'): void {
    const p = document.createElement('p');
    p.className = 'muted';
    p.textContent = message;
    this.root.replaceChildren(p);
  }

  show(chunk: ChunkInfo, result: ChunkResult): void {
    const header = document.createElement('dl');
    header.className = 'fields header';
    const rows: [string, string][] = [
      ['type', chunk.type], ['version', chunk.version], ['id', String(chunk.id)], ['parent', String(chunk.parent)],
      ['offset', `${chunk.offset} (0x${chunk.offset.toString(16)})`], ['size', `${chunk.size} bytes`],
    ];
    if (chunk.name !== undefined) rows.splice(3, 0, ['name', chunk.name]);
    for (const [key, value] of rows) header.append(...pair(key, value));

    // chunk_json wraps the decoded body in `fields`, beside a copy of the header.
    const decoded = fieldsOf(result.details);
    const raw = isRaw(decoded);
    const children: Node[] = [header];
    if (!raw) {
      const fields = document.createElement('div');
      fields.className = 'decoded';
      fields.append(render(decoded, 0));
      children.push(fields);
    } else {
      const note = document.createElement('p');
      note.className = 'muted';
      note.textContent = 'The codec does not know this chunk: it is kept byte for byte and written back as it is.';
      children.push(note);
    }
    const bytes = document.createElement('details');
    bytes.className = 'hex';
    bytes.open = raw;
    const summary = document.createElement('summary');
    const shown = result.source.byteLength;
    summary.textContent = shown < result.sourceSize
      ? `Bytes (first ${formatSize(shown)} of ${formatSize(result.sourceSize)})`
      : `Bytes (${formatSize(result.sourceSize)})`;
    const pre = document.createElement('pre');
    pre.textContent = hexDump(new Uint8Array(result.source), chunk.offset);
    bytes.append(summary, pre);
    children.push(bytes);
    this.root.replaceChildren(...children);
  }
}

function fieldsOf(details: unknown): unknown {
  if (details && typeof details === 'object' && 'fields' in details) return (details as { fields: unknown }).fields;
  return details;
}

function isRaw(details: unknown): boolean {
  if (details === null || details === undefined) return true;
  if (typeof details !== 'object') return false;
  const d = details as Record<string, unknown>;
  return d.raw === true;
}

function pair(key: string, value: string | Node): [HTMLElement, HTMLElement] {
  const dt = document.createElement('dt');
  dt.textContent = key;
  const dd = document.createElement('dd');
  if (typeof value === 'string') dd.textContent = value;
  else dd.append(value);
  return [dt, dd];
}

function isColour(key: string, value: unknown): value is number[] {
  return /colou?r|rgb|^stone$|^vein$|^grain$|^wood$|^light$|^dark$/i.test(key) && Array.isArray(value)
    && (value.length === 3 || value.length === 4) && value.every((v) => typeof v === 'number');
}

function swatch(value: number[]): HTMLElement {
  const box = document.createElement('span');
  box.className = 'swatch-row';
  const chip = document.createElement('span');
  chip.className = 'swatch';
  const scale = value.slice(0, 3).some((v) => v > 1) ? 1 : 255;
  const [r, g, b] = value.map((v) => Math.round(Math.min(255, Math.max(0, v * scale))));
  chip.style.backgroundColor = `rgb(${r ?? 0}, ${g ?? 0}, ${b ?? 0})`;
  const text = document.createElement('span');
  text.textContent = value.map(formatNumber).join(', ');
  box.append(chip, text);
  return box;
}

function formatNumber(value: number): string {
  return Number.isInteger(value) ? String(value) : String(Math.round(value * 1e6) / 1e6);
}

function render(value: unknown, depth: number, key = ''): Node {
  if (value === null || value === undefined) return document.createTextNode('—');
  if (typeof value === 'number') return document.createTextNode(formatNumber(value));
  if (typeof value !== 'object') return document.createTextNode(String(value));
  if (isColour(key, value)) return swatch(value);
  if (Array.isArray(value)) {
    if (value.every((v) => typeof v === 'number') && value.length <= 16) {
      return document.createTextNode(`[${value.map((v) => formatNumber(v as number)).join(', ')}]`);
    }
    const list = document.createElement('ol');
    list.className = 'items';
    list.start = 0;
    for (const item of value.slice(0, MAX_ITEMS)) {
      const li = document.createElement('li');
      li.append(render(item, depth + 1));
      list.append(li);
    }
    if (value.length > MAX_ITEMS) {
      const more = document.createElement('li');
      more.className = 'muted';
      more.textContent = `… ${value.length - MAX_ITEMS} more (${value.length} in all)`;
      list.append(more);
    }
    return list;
  }
  const dl = document.createElement('dl');
  dl.className = 'fields';
  for (const [k, v] of Object.entries(value as Record<string, unknown>)) dl.append(...pair(k, render(v, depth + 1, k)));
  return dl;
}
