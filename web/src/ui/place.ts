// Where in a file an error or warning is: chunk, byte offset, line and column.

export interface Placed {
  chunk: { type: string; id: number } | null;
  offset: number | null;
  line: number | null;
  column: number | null;
}

export function describePlace(place: Placed): string {
  const parts: string[] = [];
  if (place.chunk) parts.push(`chunk ${place.chunk.type.trim()} #${place.chunk.id}`);
  // Binary places carry line 0: lines count from 1, so 0 means "no line".
  if (place.line) {
    parts.push(place.column ? `line ${place.line}, column ${place.column}` : `line ${place.line}`);
  }
  if (place.offset !== null && place.offset !== undefined) parts.push(`byte offset ${place.offset} (0x${place.offset.toString(16)})`);
  return parts.join(', ');
}

/** The place, unless the message already says it (the codec's messages often do). */
export function placeUnlessSaid(message: string, place: Placed): string {
  if (place.offset !== null && place.offset !== undefined && new RegExp(`\\bbyte ${place.offset}\\b`).test(message)) return '';
  if (place.line && new RegExp(`\\bline ${place.line}\\b`).test(message)) return '';
  return describePlace(place);
}
