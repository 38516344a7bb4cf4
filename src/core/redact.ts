// Keys never reach a log, a status line or an error event: URL parameters that carry
// credentials are masked wherever text leaves the engine.

const SECRET_PARAMS = /([?&](?:key|api_?key|token|access_token|session|sig|signature)=)[^&#\s"')]+/gi;

export function redactSecrets(text: string): string {
  return text.replace(SECRET_PARAMS, '$1…');
}
