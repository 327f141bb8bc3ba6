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

/** A place that points nowhere: the writers' errors are about the model, not a position in the file. */
function nowhere(place: Placed): boolean {
  return !place.chunk && !place.line && !place.offset;
}

/**
 * The sentence and the place of an error or warning, from its fields. A codec error or an export
 * warning brings its sentence alone as `text` (its `message` holds the place too); without `text`
 * the message holds no place (`info` warnings, the bridge's own errors) and is shown whole.
 */
export function sentenceAndPlace(item: { message: string; text?: string } & Placed): { sentence: string; place: string } {
  const sentence = item.text ?? item.message;
  return { sentence, place: item.text !== undefined && nowhere(item) ? '' : describePlace(item) };
}

/** The one-line form every list of errors and warnings shows: `sentence (place)`. */
export function sentenceWithPlace(item: Parameters<typeof sentenceAndPlace>[0]): string {
  const { sentence, place } = sentenceAndPlace(item);
  return place ? `${sentence} (${place})` : sentence;
}
