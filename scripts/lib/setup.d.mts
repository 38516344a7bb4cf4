// Types for setup.mjs, so TypeScript tests can import "npm start's code path".

export declare const repoRoot: string;
export declare const CHROMIUM_PATH: string;
export declare class StepError extends Error {
  constructor(message: string, exitCode?: number);
  exitCode: number;
}
export declare function run(
  cmd: string,
  args?: readonly string[],
  opts?: { env?: NodeJS.ProcessEnv; cwd?: string },
): Promise<number>;
export declare function depsOutOfDate(): string | null;
export declare function ensureDeps(): Promise<void>;
export declare function build(): Promise<void>;
export declare function ensureChromium(): Promise<void>;
export declare function ensureDemoTiles(): Promise<void>;
export declare function ensureDemoRecording(): Promise<void>;
