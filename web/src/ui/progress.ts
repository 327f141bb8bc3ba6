// The progress bar's scale: each step of opening a file owns a share of the bar, in the order
// the steps happen, so the bar only moves forward. Parsing is the long step for big files (the
// worker reports it as it goes); the others are short or cannot report from inside.
import type { WorkerStage } from '../codec/protocol';

export type Stage = 'reading the drop' | 'fetching' | WorkerStage | 'showing';

/** Where each stage starts on the bar (0..1); a stage ends where the next one starts. */
const STARTS: readonly (readonly [Stage, number])[] = [
  ['reading the drop', 0],
  ['fetching', 0],
  ['loading codec', 0.02],
  ['reading file', 0.04],
  ['parsing', 0.08],
  ['converting', 0.7],
  ['sending', 0.88],
  ['showing', 0.92],
];

export interface Progress {
  stage: Stage;
  /** The bar's value, 0..1. */
  value: number;
}

export function progressAt(stage: Stage, fraction = 0): Progress {
  const at = STARTS.findIndex(([s]) => s === stage);
  const start = STARTS[at]?.[1] ?? 0;
  const end = STARTS.slice(at + 1).find(([, s]) => s > start)?.[1] ?? 1;
  const clamped = Math.min(1, Math.max(0, Number.isFinite(fraction) ? fraction : 0));
  return { stage, value: start + (end - start) * clamped };
}
