// The tests use the same Chromium launcher as the render CLI.
export * from '../../src/cli/chromium';
