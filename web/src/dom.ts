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
