// Small DOM helpers shared by the console's parts.

export function element<K extends keyof HTMLElementTagNameMap>(
  tag: K,
  attributes: Record<string, string> = {},
  ...children: (Node | string)[]
): HTMLElementTagNameMap[K] {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attributes)) e.setAttribute(k, v);
  e.append(...children);
  return e;
}

export function button(label: string, id: string, onClick: () => void, attributes: Record<string, string> = {}): HTMLButtonElement {
  const b = element("button", { id, type: "button", ...attributes }, label);
  b.addEventListener("click", onClick);
  return b;
}

/// The body of a response, or an error with the server's message.
export async function json<T>(response: Response): Promise<T> {
  const body = await response.json().catch(() => null);
  if (!response.ok) throw new Error(body?.error?.message ?? `HTTP ${response.status}`);
  return body as T;
}

/// Offers `text` as a file download.
export function download(name: string, type: string, text: string) {
  const url = URL.createObjectURL(new Blob([text], { type }));
  const a = element("a", { href: url, download: name });
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 1000);
}

/// This page's clock in ms since the Unix epoch, at the resolution of `performance.now()`: what
/// its messages are stamped with (the server learns the offset to its own clock).
export function wallClockMs(): number {
  return performance.timeOrigin + performance.now();
}

/// Whether WebGL runs on a GPU, not a software rasteriser. The browser's own test (a context that
/// is to fail on a "major performance caveat") passes SwiftShader where it is enabled, as in
/// headless Chromium; the driver's name tells.
export function webglIsAccelerated(): boolean {
  const probe = document.createElement("canvas");
  const gl = probe.getContext("webgl2", { failIfMajorPerformanceCaveat: true }) ?? probe.getContext("webgl", { failIfMajorPerformanceCaveat: true });
  if (!gl) return false;
  const info = gl.getExtension("WEBGL_debug_renderer_info");
  const renderer = String(gl.getParameter(info ? info.UNMASKED_RENDERER_WEBGL : gl.RENDERER));
  gl.getExtension("WEBGL_lose_context")?.loseContext();
  return !/swiftshader|llvmpipe|softpipe|software|basic render/i.test(renderer);
}
