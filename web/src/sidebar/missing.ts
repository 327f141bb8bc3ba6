// The textures a model names that were not dropped with it: one line each, under a hint to drop
// the folder that holds them (dropping images alone re-textures the model on screen).

export function showMissingTextures(box: HTMLElement, names: readonly string[]): void {
  box.hidden = names.length === 0;
  const list = box.querySelector('ul');
  if (!list) return;
  // Appended one by one: a spread of 130,000 names into one call overflows the stack.
  const fragment = document.createDocumentFragment();
  for (const name of names) {
    const li = document.createElement('li');
    li.textContent = name;
    fragment.append(li);
  }
  list.replaceChildren(fragment);
}
