// The materials list: one entry per material of the GLB, with its colour, the picture of its
// texture when the texture was found (and the texture's name when it was not), and the objects
// that use it (a click selects that object's chunk).
import type { MaterialInfo } from '../codec/protocol';

export class MaterialsList {
  /** Object URLs of the thumbnails on show, revoked when the list changes. */
  private urls: string[] = [];
  /** Called with the chunk of an object or material the user chose in the list. */
  onSelect: (chunk: number) => void = () => {};

  constructor(private readonly root: HTMLElement) {}

  show(materials: readonly MaterialInfo[] | null, note = ''): void {
    for (const url of this.urls) URL.revokeObjectURL(url);
    this.urls = [];
    if (!materials || materials.length === 0) {
      const p = document.createElement('p');
      p.className = 'muted';
      p.textContent = note || (materials ? 'The model has no materials.' : 'Reading the materials…');
      this.root.replaceChildren(p);
      return;
    }
    const list = document.createElement('ul');
    list.className = 'materials';
    list.setAttribute('aria-label', `${materials.length} material${materials.length === 1 ? '' : 's'}`);
    // One by one: a spread of 130,000 materials into one call overflows the stack.
    for (const material of materials) list.append(this.item(material));
    this.root.replaceChildren(list);
  }

  private item(material: MaterialInfo): HTMLElement {
    const li = document.createElement('li');
    li.className = 'material';
    li.dataset.testid = 'material';
    li.dataset.name = material.name;
    const head = document.createElement('div');
    head.className = 'material-head';
    const swatch = document.createElement('span');
    swatch.className = 'swatch';
    swatch.dataset.testid = 'material-colour';
    const [r, g, b] = material.colour.map((c) => Math.round(c * 255));
    swatch.style.backgroundColor = `rgb(${r}, ${g}, ${b})`;
    swatch.style.opacity = String(Math.max(0.15, material.opacity));
    swatch.title = `colour ${r}, ${g}, ${b}${material.opacity < 1 ? `, opacity ${material.opacity}` : ''}`;
    const name = this.chooser(material.name, material.chunk);
    name.classList.add('material-name');
    head.append(swatch, name);
    li.append(head);

    for (const texture of material.textures) {
      const row = document.createElement('div');
      row.className = 'material-texture';
      row.dataset.role = texture.role;
      row.dataset.found = String(texture.found);
      const label = texture.role === 'bump' ? 'bump map' : 'texture';
      if (texture.image) {
        const img = document.createElement('img');
        const url = URL.createObjectURL(texture.image);
        this.urls.push(url);
        img.src = url;
        img.alt = `${label} ${texture.path}`;
        img.dataset.testid = 'material-texture';
        img.width = 48;
        img.height = 48;
        row.append(img);
      }
      const text = document.createElement('span');
      if (!texture.found) {
        text.className = 'missing';
        text.dataset.testid = 'material-missing';
      }
      text.textContent = texture.found ? `${label} ${texture.path}` : `${label} ${texture.path} not found`;
      row.append(text);
      li.append(row);
    }

    const users = document.createElement('div');
    users.className = 'material-users';
    users.dataset.testid = 'material-users';
    if (material.users.length === 0) users.textContent = 'used by no object';
    else {
      users.append('used by ');
      material.users.forEach((user, i) => {
        if (i > 0) users.append(', ');
        users.append(this.chooser(user.name || 'an unnamed object', user.chunk));
      });
    }
    li.append(users);
    return li;
  }

  /** The name as a button that selects `chunk`, or as text when there is none. */
  private chooser(label: string, chunk: number | null): HTMLElement {
    if (chunk === null) {
      const span = document.createElement('span');
      span.textContent = label;
      return span;
    }
    const button = document.createElement('button');
    button.type = 'button';
    button.className = 'link';
    button.textContent = label;
    button.addEventListener('click', () => this.onSelect(chunk));
    return button;
  }
}
