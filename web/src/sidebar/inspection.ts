// The materials and validation tabs: asks the worker to inspect each opened model once (after
// its first frame and its exports), keeps the answer in the store beside the model, and renders
// the current model's answer into both panels. The Khronos validator runs only while its tab is
// the one shown: loading and running it cost each opened model 0.3 s of CPU that nobody used
// unless they looked.
import { CodecFailure, type CodecBridge } from '../codec/bridge';
import type { Store, Model } from '../state/store';
import { MaterialsList } from './materials';
import { showValidation } from './validation';

/** GLBs bigger than this are validated only on request: the validator takes seconds on them and
 *  the worker's other jobs (chunk details) would wait behind it. */
export const VALIDATE_UNASKED_BYTES = 16 * 1024 * 1024;

export class InspectionPanels {
  readonly materials: MaterialsList;
  private readonly asked = new Set<string>();
  /** Models the validator was asked for, and those whose validation panel has its last word
   *  (the validator's report, or why there is none). */
  private readonly validating = new Set<string>();
  private readonly answered = new Set<string>();
  private validationShown = false;

  constructor(
    private readonly store: Store,
    private readonly bridge: CodecBridge,
    private readonly validation: HTMLElement,
    materials: HTMLElement,
    /** GLBs bigger than this wait for a click before the validator runs. */
    private readonly validateUnasked = VALIDATE_UNASKED_BYTES,
  ) {
    this.materials = new MaterialsList(materials);
    store.subscribe((state, previous) => {
      if (state.current === previous.current && state.models === previous.models) return;
      const model = this.store.model;
      const before = previous.models.find((m) => m.key === state.current);
      if (state.current === previous.current && model?.inspection === before?.inspection && model?.result === before?.result) return;
      this.render(model);
    });
    this.render(null);
  }

  /** The tab list shows `panel`: on the validation panel, the current model is validated. */
  panelShown(panel: string): void {
    this.validationShown = panel === this.validation.id;
    const model = this.store.model;
    if (this.validationShown && model) void this.inspect(model);
  }

  /** Starts the inspection of `model` (once per opened model, and once more with the validator
   *  when its panel is shown; `validate` asks for the validator whatever the GLB's size). */
  async inspect(model: Model, validate = false): Promise<void> {
    const result = model.result;
    if (!result) return;
    const glb = result.glbBlob;
    const run = validate || (this.validationShown && this.validatesUnasked(glb));
    if (run ? this.validating.has(model.key) : this.asked.has(model.key)) return;
    this.asked.add(model.key);
    if (run) this.validating.add(model.key);
    try {
      const inspection = await this.bridge.inspect({ key: model.key, model: model.source, textures: model.textures }, glb, run);
      // An inspection without the validator does not replace one with it.
      if (!run && this.answered.has(model.key)) return;
      if (run) this.answered.add(model.key);
      this.store.updateModel(model.key, { inspection });
    } catch (thrown) {
      // Cancelled by a newer drop: the model is asked again when it is shown again.
      this.asked.delete(model.key);
      if (run) this.validating.delete(model.key);
      if (thrown instanceof CodecFailure && thrown.error.code === 'cancelled') return;
      this.answered.add(model.key);
      const message = thrown instanceof Error ? thrown.message : String(thrown);
      this.store.updateModel(model.key, {
        inspection: { validator: null, validatorNote: `The model could not be inspected (${message}).`, problems: [], materials: [] },
      });
    }
  }

  private validatesUnasked(glb: Blob | null): boolean {
    return glb !== null && glb.size <= this.validateUnasked;
  }

  private render(model: Model | null): void {
    const result = model?.result;
    if (!model || !result) {
      showValidation(this.validation, { inspection: null, warnings: [], note: 'Open a model to validate it.' }, () => {});
      this.materials.show([], 'Open a model to list its materials.');
      return;
    }
    const inspection = model.inspection ?? null;
    // Not validated yet, but small enough to be validated as soon as its panel is shown.
    const pending = inspection !== null && !this.answered.has(model.key) && this.validatesUnasked(result.glbBlob);
    showValidation(this.validation, { inspection: pending ? null : inspection, warnings: [...result.info.warnings, ...result.warnings] },
      () => void this.inspect(model, true));
    if (!result.glb && !result.glbBlob) this.materials.show([], 'The file did not convert: it has no materials to list.');
    else this.materials.show(inspection ? inspection.materials : null);
  }
}
