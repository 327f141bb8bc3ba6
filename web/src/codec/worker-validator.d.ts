// The Khronos glTF validator (npm gltf-validator) ships no types: the part of it the worker uses.
declare module 'gltf-validator' {
  export interface ValidationOptions {
    uri?: string;
    format?: 'glb' | 'gltf';
    maxIssues?: number;
    writeTimestamp?: boolean;
    ignoredIssues?: string[];
  }
  export function validateBytes(data: Uint8Array, options?: ValidationOptions): Promise<unknown>;
  export function version(): string;
}
