// Nests the flat chunk list by the owner the codec resolved for each chunk (`parent_index`):
// ids are not unique, so the rule for which chunk a parent id means lives in one place, the
// codec's tree module.
import type { ChunkInfo } from '../codec/protocol';

export interface TreeNode {
  index: number;
  chunk: ChunkInfo;
  children: TreeNode[];
  depth: number;
}

export function nest(chunks: readonly ChunkInfo[]): TreeNode[] {
  const roots: TreeNode[] = [];
  const nodes: TreeNode[] = [];
  chunks.forEach((chunk, index) => {
    // An owner always comes earlier in the file, so it is already in `nodes`.
    const parent = chunk.parent_index !== null ? nodes[chunk.parent_index] : undefined;
    const node: TreeNode = { index, chunk, children: [], depth: parent ? parent.depth + 1 : 0 };
    if (parent) parent.children.push(node);
    else roots.push(node);
    nodes.push(node);
  });
  return roots;
}
