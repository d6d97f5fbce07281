// The message log: what failed and what to do about it, kept on screen until dismissed (the
// session line is rewritten every tick, so nothing that must be read goes there).

import { element } from "./dom";

const KEPT = 8;

export type Level = "error" | "warning" | "info";

export class Messages {
  readonly list = element("ul", { id: "messages", "aria-live": "polite" });

  /// Shows `text`; the same text again only refreshes its time.
  show(text: string, level: Level = "error") {
    const time = new Date().toLocaleTimeString();
    for (const li of Array.from(this.list.children)) {
      if ((li as HTMLElement).dataset.text === text) li.remove();
    }
    const dismiss = element("button", { type: "button", class: "dismiss", "aria-label": "dismiss" }, "×");
    const item = element("li", { class: level, "data-text": text }, element("time", {}, time), " ", text, dismiss);
    dismiss.addEventListener("click", () => item.remove());
    this.list.prepend(item);
    while (this.list.children.length > KEPT) this.list.lastElementChild?.remove();
  }
}
