// The textures a model names that were not dropped with it: one line each, under a hint to drop
// the folder that holds them (dropping images alone re-textures the model on screen).

export function showMissingTextures(box: HTMLElement, names: readonly string[]): void {
  box.hidden = names.length === 0;
  const list = box.querySelector('ul');
  if (!list) return;
  list.replaceChildren(...names.map((name) => {
    const li = document.createElement('li');
    li.textContent = name;
    return li;
  }));
}
