// The materials and validation tabs: asks the worker to inspect each opened model once (after
// its first frame and its exports), keeps the answer in the store beside the model, and renders
// the current model's answer into both panels.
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

  /** Starts the inspection of `model` (once per opened model; `validate` forces the validator). */
  async inspect(model: Model, validate = false): Promise<void> {
    const result = model.result;
    if (!result || (this.asked.has(model.key) && !validate)) return;
    this.asked.add(model.key);
    const glb = result.glbBlob;
    const run = validate || (glb !== null && glb.size <= this.validateUnasked);
    try {
      const inspection = await this.bridge.inspect({ key: model.key, model: model.source, textures: model.textures }, glb, run);
      this.store.updateModel(model.key, { inspection });
    } catch (thrown) {
      // Cancelled by a newer drop: the model is asked again when it is shown again.
      this.asked.delete(model.key);
      if (thrown instanceof CodecFailure && thrown.error.code === 'cancelled') return;
      const message = thrown instanceof Error ? thrown.message : String(thrown);
      this.store.updateModel(model.key, {
        inspection: { validator: null, validatorNote: `The model could not be inspected (${message}).`, problems: [], materials: [] },
      });
    }
  }

  private render(model: Model | null): void {
    const result = model?.result;
    if (!model || !result) {
      showValidation(this.validation, { inspection: null, warnings: [], note: 'Open a model to validate it.' }, () => {});
      this.materials.show([], 'Open a model to list its materials.');
      return;
    }
    const inspection = model.inspection ?? null;
    showValidation(this.validation, { inspection, warnings: [...result.info.warnings, ...result.warnings] }, () => void this.inspect(model, true));
    if (!result.glb && !result.glbBlob) this.materials.show([], 'The file did not convert: it has no materials to list.');
    else this.materials.show(inspection ? inspection.materials : null);
  }
}
