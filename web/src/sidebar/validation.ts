// The validation panel: the Khronos validator's report on the GLB we produced, next to the
// codec's own structure checks and the reader's and converter's warnings, each with its place
// (a JSON pointer or GLB byte offset for the validator; chunk, byte offset or line for ours).
// Everything is set as text.
import type { CodecWarning, Inspection, ValidatorMessage, ValidatorReport } from '../codec/protocol';
import { describePlace } from '../ui/place';
import { capByCode, moreRow } from '../ui/capped';

const SEVERITIES = ['error', 'warning', 'info', 'hint'] as const;

export interface ValidationView {
  /** Null while the worker is still inspecting. */
  inspection: Inspection | null;
  /** The reader's and the converter's warnings, as the open gave them. */
  warnings: readonly CodecWarning[];
  /** Why there is nothing to inspect (no model, or it failed). */
  note?: string;
}

/** Renders the panel; `onValidate` runs the validator on request (big GLBs are not validated unasked). */
export function showValidation(root: HTMLElement, view: ValidationView, onValidate: () => void): void {
  if (view.note) {
    root.replaceChildren(paragraph(view.note, 'muted'));
    root.dataset.state = 'empty';
    return;
  }
  const { inspection, warnings } = view;
  const children: Node[] = [];
  children.push(heading('Khronos glTF validator'));
  if (!inspection) {
    children.push(paragraph('Validating…', 'muted'));
  } else if (inspection.validator) {
    children.push(...validatorSection(inspection.validator));
  } else {
    children.push(paragraph(inspection.validatorNote ?? 'No report.', 'muted'));
    if (inspection.validatorNote && /when asked/.test(inspection.validatorNote)) {
      const button = document.createElement('button');
      button.type = 'button';
      button.dataset.testid = 'validate-now';
      button.textContent = 'Validate the GLB';
      button.addEventListener('click', () => {
        button.disabled = true;
        button.textContent = 'Validating…';
        onValidate();
      });
      children.push(button);
    }
  }
  children.push(heading('Structure checks (cobweb)'));
  if (!inspection) children.push(paragraph('Checking…', 'muted'));
  else children.push(ourList(inspection.problems, 'problem', 'The file’s structure has no problems.'));
  children.push(heading('Reader and converter warnings'));
  children.push(ourList(warnings, 'warning', 'No warnings.'));
  root.replaceChildren(...children);
  const clean = inspection?.validator && inspection.validator.errors + inspection.validator.warnings === 0
    && inspection.problems.length === 0 && warnings.length === 0;
  root.dataset.state = !inspection ? 'loading' : clean ? 'clean' : 'issues';
  if (clean) root.prepend(paragraph('No problems and no warnings: the validator, the structure checks and the converter found nothing.', 'all-clear'));
}

function validatorSection(report: ValidatorReport): Node[] {
  const summary = document.createElement('p');
  summary.dataset.testid = 'validator-summary';
  summary.dataset.errors = String(report.errors);
  summary.dataset.warnings = String(report.warnings);
  summary.dataset.infos = String(report.infos);
  summary.dataset.hints = String(report.hints);
  const count = (n: number, what: string) => `${n} ${what}${n === 1 ? '' : 's'}`;
  summary.textContent = `${count(report.errors, 'error')}, ${count(report.warnings, 'warning')}, ${count(report.infos, 'info')}, ${count(report.hints, 'hint')} (validator ${report.version})`;
  summary.className = report.errors > 0 ? 'bad' : '';
  const nodes: Node[] = [summary];
  if (report.messages.length > 0) {
    const list = document.createElement('ul');
    list.className = 'issues';
    for (const message of report.messages) list.append(validatorItem(message));
    nodes.push(list);
    if (report.truncated) nodes.push(paragraph('More messages than listed: the counts are of all of them.', 'muted'));
  } else {
    nodes.push(paragraph('The validator has nothing to say about the GLB.', 'muted'));
  }
  return nodes;
}

function validatorItem(message: ValidatorMessage): HTMLElement {
  const li = document.createElement('li');
  li.dataset.testid = 'validator-message';
  const severity = SEVERITIES[message.severity] ?? 'info';
  li.dataset.severity = severity;
  li.dataset.code = message.code;
  const place = message.pointer ?? (message.offset !== null ? `byte offset ${message.offset}` : '');
  li.append(tag(severity), text(` ${message.code}: ${message.message}`));
  if (place) li.append(placeText(place));
  return li;
}

function ourList(items: readonly CodecWarning[], kind: 'problem' | 'warning', none: string, all = false): HTMLElement {
  if (items.length === 0) {
    const p = paragraph(none, 'muted');
    p.dataset.testid = `no-${kind}s`;
    return p;
  }
  const list = document.createElement('ul');
  list.className = 'issues';
  const { shown, hidden } = all ? { shown: items, hidden: [] } : capByCode(items);
  for (const item of shown) {
    const li = document.createElement('li');
    li.dataset.testid = `our-${kind}`;
    li.dataset.code = item.code;
    li.append(tag(kind), text(` ${item.code}: ${item.message}`));
    const place = describePlace(item);
    if (place) li.append(placeText(place));
    list.append(li);
  }
  for (const [code, count] of hidden) list.append(moreRow(code, count, kind, () => list.replaceWith(ourList(items, kind, none, true))));
  return list;
}

function heading(title: string): HTMLElement {
  const h = document.createElement('h3');
  h.textContent = title;
  return h;
}

function paragraph(content: string, className: string): HTMLElement {
  const p = document.createElement('p');
  p.className = className;
  p.textContent = content;
  return p;
}

function tag(kind: string): HTMLElement {
  const span = document.createElement('span');
  span.className = `tag ${kind}`;
  span.textContent = kind;
  return span;
}

function text(content: string): Text {
  return document.createTextNode(content);
}

function placeText(place: string): HTMLElement {
  const span = document.createElement('span');
  span.className = 'place';
  span.dataset.testid = 'place';
  span.textContent = ` (${place})`;
  return span;
}
