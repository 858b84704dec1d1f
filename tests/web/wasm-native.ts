// Shared by the wasm*.test.ts files: the real module under Node, the committed model and the
// release CLI, and whether all of them are present (tests skip, saying why, when not).
import { execFileSync } from 'node:child_process';
import { existsSync, readFileSync } from 'node:fs';

const at = (p: string) => new URL(`../../${p}`, import.meta.url);
const WASM = at('web/pkg/eigengait_wasm_bg.wasm');
const JS = at('web/pkg/eigengait_wasm.js');
const MODEL = at('public/models/gait.egm');
const CLI = at('rust/target/release/eigengait');

export const ready = [WASM, JS, MODEL, CLI].every((u) => existsSync(u));

export function skipNote(name: string): void {
  if (!ready)
    console.log(
      `SKIPPED ${name}: needs web/pkg, public/models/gait.egm and the release CLI (cargo build --release)`,
    );
}

/** Runs the native CLI on the committed model; throws with its stderr on failure. */
export function cli(args: string[], input?: string): string {
  return execFileSync(CLI.pathname, [...args, '--model', MODEL.pathname], {
    encoding: 'utf8',
    input,
  });
}

type Wasm = typeof import('../../web/pkg/eigengait_wasm.js');

/** The initialised wasm module and a GaitModel of the committed model. Called inside
 *  `describe.skipIf(!ready)`, whose tests never run when not ready: then both are null. */
export async function load(): Promise<{ wasm: Wasm; model: InstanceType<Wasm['GaitModel']> }> {
  if (!ready) return { wasm: null, model: null } as unknown as Awaited<ReturnType<typeof load>>;
  const wasm: Wasm = await import(/* @vite-ignore */ JS.href);
  wasm.initSync({ module: readFileSync(WASM) });
  return { wasm, model: new wasm.GaitModel(new Uint8Array(readFileSync(MODEL))) };
}
