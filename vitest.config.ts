// Vitest: unit tests of the web code and of the real WebAssembly module under Node.
import { defineConfig } from 'vitest/config';

export default defineConfig({
  test: {
    include: ['tests/web/**/*.test.ts'],
    environment: 'node',
    testTimeout: 60000,
  },
});
