// The few Node APIs the tests use, typed here so that type-checking needs no @types/node.
declare module 'node:fs' {
  export function readFileSync(path: string | URL): Uint8Array & { toString(encoding?: string): string };
  export function readFileSync(path: string | URL, encoding: 'utf8'): string;
  export function existsSync(path: string | URL): boolean;
}
declare const process: { env: Record<string, string | undefined> };
declare const Buffer: { from(text: string): Uint8Array };
