// Vite for the crowd benchmark's demo page alone (bench/crowd-lib.mjs starts it): this folder is
// the root, the app's public/ serves the model, and the page imports the app's crowd from web/src.
import { fileURLToPath } from 'node:url';
import { defineConfig } from 'vite';

const here = fileURLToPath(new URL('.', import.meta.url));

export default defineConfig({
  root: here,
  publicDir: `${here}../../public`,
  server: { host: '127.0.0.1', fs: { allow: [`${here}../..`] } },
});
