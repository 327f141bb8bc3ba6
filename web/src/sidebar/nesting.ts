// Nests the flat chunk list by parent id. Ids are not unique (OLay reuses its object's id,
// BitM/RSOb/END use 0): a parent id means the nearest earlier chunk with that id that can own
// children (FORMAT-NOTES.md).
import type { ChunkInfo } from '../codec/protocol';

/** Chunk types that never own children. */
const LEAVES = new Set(['OLay', 'END ', 'END', 'BitM', 'RSOb', 'Unit', 'ObRQ', 'Axes', 'Chan', 'PhAn', 'ShBx']);

export interface TreeNode {
  index: number;
  chunk: ChunkInfo;
  children: TreeNode[];
  depth: number;
}

export function nest(chunks: readonly ChunkInfo[]): TreeNode[] {
  const roots: TreeNode[] = [];
  /** Latest owner-capable node by id, as the walk goes on. */
  const owners = new Map<number, TreeNode>();
  chunks.forEach((chunk, index) => {
    // Parent 0 is the top level (the file itself).
    const parent = chunk.parent !== 0 ? owners.get(chunk.parent) : undefined;
    const node: TreeNode = { index, chunk, children: [], depth: parent ? parent.depth + 1 : 0 };
    if (parent) parent.children.push(node);
    else roots.push(node);
    if (!LEAVES.has(chunk.type)) owners.set(chunk.id, node);
  });
  return roots;
}
