// The download links: the file again in the chosen flavour (same base name and extension), and
// the .glb and .gltf, each the codec's exact bytes behind a blob: URL. Old URLs are revoked.
import type { ExportFormat } from '../codec/protocol';
import type { Flavour, Model } from '../state/store';

export interface Links {
  cob: HTMLAnchorElement;
  glb: HTMLAnchorElement;
  gltf: HTMLAnchorElement;
}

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
    this.links.cob.textContent = `${extension} (${flavour})`;
    this.links.cob.title = `${stem}${extension} written again as ${flavour === 'ascii' ? 'ASCII' : 'binary'}`;
  }

  /** The exports a model still needs for the links to work. */
  static missing(model: Model, flavour: Flavour): ExportFormat[] {
    return ([flavour, 'gltf'] as ExportFormat[]).filter((format) => !model.exports[format]);
  }

  private set(link: HTMLAnchorElement, blob: Blob | null, fileName: string): void {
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
      link.setAttribute('aria-disabled', 'true');
      return;
    }
    const url = URL.createObjectURL(blob);
    this.urls.set(link, { blob, url });
    link.href = url;
    link.setAttribute('aria-disabled', 'false');
  }
}
