// The Node APIs the wasm*.test.ts files add to helpers/node-shim.d.ts (no @types/node here).
declare module 'node:fs' {
  export function mkdtempSync(prefix: string): string;
}
declare module 'node:os' {
  export function tmpdir(): string;
}
declare module 'node:path' {
  export function join(...parts: string[]): string;
}
declare module 'node:child_process' {
  export function execFileSync(file: string, args: string[], options: { encoding: 'utf8'; input?: string }): string;
}
