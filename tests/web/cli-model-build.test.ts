// `eigengait model build`'s feature flags: a parameter out of range or meant for another kind
// is refused, naming the flag and what is allowed, before any data is read.
import { execFileSync } from 'node:child_process';
import { existsSync } from 'node:fs';
import { describe, expect, it } from 'vitest';

const CLI = new URL('../../rust/target/release/eigengait', import.meta.url).pathname;

/** The CLI's standard error for these arguments (it must fail). */
function refused(args: string[]): string {
  try {
    execFileSync(
      CLI,
      ['model', 'build', '--data', '/nonexistent', '--out', '/nonexistent/x.egm', ...args],
      {
        encoding: 'utf8',
        stdio: 'pipe',
      },
    );
  } catch (e) {
    return String((e as { stderr?: string }).stderr);
  }
  throw new Error(`eigengait model build ${args.join(' ')} succeeded`);
}

describe.skipIf(!existsSync(CLI))('eigengait model build --features', () => {
  it('refuses bad feature parameters by name', () => {
    expect(refused(['--features', 'spectral'])).toContain(
      '--features must be one of time, fourier, wavelet (got spectral)',
    );
    expect(refused(['--features', 'fourier', '--harmonics', '40'])).toContain(
      'harmonics: must be in 1..=32 (got 40)',
    );
    expect(refused(['--features', 'wavelet', '--levels', '0'])).toContain(
      'levels: must be in 1..=6 (got 0)',
    );
    expect(refused(['--features', 'wavelet', '--wavelet', 'db9'])).toContain(
      '--wavelet must be one of haar, db2 (got db9)',
    );
    expect(refused(['--harmonics', '8'])).toContain(
      '--harmonics applies to --features fourier (got --features time)',
    );
    expect(refused(['--features', 'fourier', '--levels', '3'])).toContain(
      '--levels applies to --features wavelet',
    );
  });
});
