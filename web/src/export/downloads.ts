// The download links: the file again in the chosen flavour (same base name and extension), and
// the .glb and .gltf, each the codec's exact bytes behind a blob: URL. Old URLs are revoked.
// OBJ (a zip with the .mtl and textures) and STL are made when first asked for: until then the
// link is enabled without a URL, and main.ts fetches the export on click. A model converted from
// a dropped glTF/OBJ also offers its .cob and textures as one zip.
import type { ExportFormat } from '../codec/protocol';
import type { Flavour, Model } from '../state/store';

export interface Links {
  cob: HTMLAnchorElement;
  glb: HTMLAnchorElement;
  gltf: HTMLAnchorElement;
  obj: HTMLAnchorElement;
  stl: HTMLAnchorElement;
  imported: HTMLAnchorElement;
}

/** Exports made only when their link is clicked. */
export const ON_DEMAND: ExportFormat[] = ['obj', 'stl'];

export function baseName(name: string): { stem: string; extension: string } {
  const file = name.split(/[\\/]/).pop() ?? name;
  const dot = file.lastIndexOf('.');
  return dot > 0 ? { stem: file.slice(0, dot), extension: file.slice(dot) } : { stem: file, extension: '.cob' };
}

export class Downloads {
  private readonly urls = new Map<HTMLAnchorElement, { blob: Blob; url: string }>();

  constructor(private readonly links: Links) {}

  show(model: Model | null, flavour: Flavour): void {
    const { stem, extension } = baseName(model?.name ?? 'model.cob');
    this.set(this.links.cob, model?.exports[flavour]?.blob ?? null, `${stem}${extension}`);
    this.set(this.links.glb, model?.result?.glbBlob ?? null, `${stem}.glb`);
    this.set(this.links.gltf, model?.exports.gltf?.blob ?? null, `${stem}.gltf`);
    this.set(this.links.obj, model?.exports.obj?.blob ?? null, `${stem}_obj.zip`, Boolean(model?.result));
    this.set(this.links.stl, model?.exports.stl?.blob ?? null, `${stem}.stl`, Boolean(model?.result));
    this.set(this.links.imported, model?.imported?.blob ?? null, model?.imported?.name ?? `${stem}.zip`);
    this.links.imported.hidden = !model?.imported;
    this.links.cob.textContent = `${extension} (${flavour})`;
    this.links.cob.title = `${stem}${extension} written again as ${flavour === 'ascii' ? 'ASCII' : 'binary'}`;
  }

  /** The exports a model still needs for the links to work. */
  static missing(model: Model, flavour: Flavour): ExportFormat[] {
    return ([flavour, 'gltf'] as ExportFormat[]).filter((format) => !model.exports[format]);
  }

  /** The format an on-demand link stands for, if `link` is one. */
  onDemand(link: EventTarget | null): ExportFormat | null {
    if (link === this.links.obj) return 'obj';
    if (link === this.links.stl) return 'stl';
    return null;
  }

  /** `available`: a link without a blob yet that can still be clicked (made on demand). */
  private set(link: HTMLAnchorElement, blob: Blob | null, fileName: string, available = false): void {
    const old = this.urls.get(link);
    if (old && old.blob === blob) {
      link.download = fileName;
      return;
    }
    if (old) {
      URL.revokeObjectURL(old.url);
      this.urls.delete(link);
    }
    link.download = fileName;
    if (!blob) {
      link.removeAttribute('href');
      link.setAttribute('aria-disabled', String(!available));
      return;
    }
    const url = URL.createObjectURL(blob);
    this.urls.set(link, { blob, url });
    link.href = url;
    link.setAttribute('aria-disabled', 'false');
  }
}
